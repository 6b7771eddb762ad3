#include "estimator/io/tum.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "estimator/io/atomic_file.hpp"
#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

constexpr double kQuatNormTol = 1e-3;  // accepted |‖q‖ − 1| before normalising
constexpr const char* kLayout = "'t tx ty tz qx qy qz qw'";

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

/// The line without its comment ('#' to the end).
std::string withoutComment(const std::string& s) {
  const auto hash = s.find('#');
  return hash == std::string::npos ? s : s.substr(0, hash);
}

bool isBlank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

/// Parse one token as a finite double; fails with the column name otherwise.
double parseNumber(const std::string& tok, const char* column, const std::string& file, int line) {
  const char* b = tok.c_str();
  char* end = nullptr;
  const double v = std::strtod(b, &end);
  if (end == b || *end != '\0')
    fail(file, line, std::string("column '") + column + "': expected a number, got '" + tok + "'");
  if (!std::isfinite(v))
    fail(file, line, std::string("column '") + column + "': expected a finite number, got '" + tok + "'");
  return v;
}

StampedPose parseLine(const std::string& text, const std::string& file, int line) {
  static const std::array<const char*, 8> kCols{"t", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  std::istringstream ss(text);
  std::vector<std::string> toks;
  for (std::string tok; ss >> tok;) toks.push_back(tok);
  if (toks.size() != 8)
    fail(file, line, "expected 8 numbers " + std::string(kLayout) + ", got " +
                         std::to_string(toks.size()) + " columns");
  std::array<double, 8> v{};
  for (std::size_t i = 0; i < 8; ++i) v[i] = parseNumber(toks[i], kCols[i], file, line);
  const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
  const double n = q.norm();
  if (std::abs(n - 1.0) > kQuatNormTol) {
    std::ostringstream msg;
    msg << "expected a unit quaternion (qx qy qz qw), got norm " << n << " (tolerance "
        << kQuatNormTol << ")";
    fail(file, line, msg.str());
  }
  StampedPose sp;
  sp.t = v[0];
  sp.T = Pose(q, Eigen::Vector3d(v[1], v[2], v[3]));  // Pose normalises q
  return sp;
}

void checkOrder(const StampedPose& prev, const StampedPose& cur, int prev_line,
                const std::string& file, int line) {
  if (cur.t > prev.t) return;
  std::ostringstream msg;
  msg.precision(17);
  if (cur.t == prev.t)
    msg << "duplicate timestamp " << cur.t << " (same as line " << prev_line << ")";
  else
    msg << "timestamps not sorted: " << cur.t << " is before " << prev.t << " on line " << prev_line;
  msg << "; expected strictly increasing times";
  fail(file, line, msg.str());
}

/// Shortest round-trip text of a double.
std::string shortest(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

std::string fixed9(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, 9);
  return std::string(buf.data(), r.ptr);
}

}  // namespace

std::vector<StampedPose> readTum(const std::string& path, TumOrder order, std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open trajectory file");
  std::vector<StampedPose> rows;
  std::vector<int> lines;  // file line of each row
  int line = 0;
  for (std::string text; std::getline(in, text);) {
    ++line;
    const std::string body = withoutComment(text);
    if (isBlank(body)) continue;
    StampedPose sp = parseLine(body, path, line);
    if (order == TumOrder::Strict && !rows.empty()) checkOrder(rows.back(), sp, lines.back(), path, line);
    rows.push_back(sp);
    lines.push_back(line);
  }
  if (rows.empty())
    fail(path, std::max(line, 1), "no poses in file; expected lines " + std::string(kLayout));
  if (order == TumOrder::Strict) return rows;
  std::vector<std::string> said;
  // Sorted by time, file order kept among equal stamps (so "first" below is the file's first).
  std::vector<std::size_t> idx(rows.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::size_t unsorted = 0, first_unsorted = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].t < rows[i - 1].t && unsorted++ == 0) first_unsorted = i;
  if (unsorted > 0) {
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return rows[a].t < rows[b].t; });
    said.push_back(path + ":" + std::to_string(lines[first_unsorted]) + ": " + std::to_string(unsorted) +
                   " row(s) earlier than the row before them; the trajectory is sorted by time");
  }
  std::vector<StampedPose> out;
  out.reserve(rows.size());
  std::size_t kept = 0;
  for (const std::size_t i : idx) {
    if (!out.empty() && rows[i].t == out.back().t) {
      std::ostringstream msg;
      msg.precision(17);
      msg << path << ":" << lines[i] << ": duplicate timestamp " << rows[i].t << " (first at line " << lines[kept]
          << "); the first is kept";
      said.push_back(msg.str());
      continue;
    }
    out.push_back(rows[i]);
    kept = i;
  }
  for (const auto& w : said) {
    if (warnings) warnings->push_back(w);
    else std::cerr << "warning: " << w << "\n";
  }
  return out;
}

void writeTum(const std::string& path, const std::vector<StampedPose>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& sp = poses[i];
    if (!std::isfinite(sp.t) || !sp.T.p.allFinite() || !sp.T.q.coeffs().allFinite())
      throw std::runtime_error(path + ": pose " + std::to_string(i) + " is not finite");
  }
  writeFileAtomically(path, [&](std::ostream& os) {
    os << "# t tx ty tz qx qy qz qw  (s, m, unit quaternion of R_w_b)\n";
    for (const auto& sp : poses) {
      const auto& p = sp.T.p;
      const auto& q = sp.T.q;
      os << fixed9(sp.t) << ' ' << shortest(p.x()) << ' ' << shortest(p.y()) << ' '
         << shortest(p.z()) << ' ' << shortest(q.x()) << ' ' << shortest(q.y()) << ' '
         << shortest(q.z()) << ' ' << shortest(q.w()) << '\n';
    }
  });
}

}  // namespace gf
