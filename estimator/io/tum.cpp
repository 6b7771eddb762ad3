#include "estimator/io/tum.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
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

bool isBlankOrComment(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  return first == std::string::npos || s[first] == '#';
}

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

std::vector<StampedPose> readTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open trajectory file");
  std::vector<StampedPose> out;
  int line = 0, prev_line = 0;
  for (std::string text; std::getline(in, text);) {
    ++line;
    if (isBlankOrComment(text)) continue;
    StampedPose sp = parseLine(text, path, line);
    if (!out.empty()) checkOrder(out.back(), sp, prev_line, path, line);
    out.push_back(sp);
    prev_line = line;
  }
  if (out.empty())
    fail(path, std::max(line, 1), "no poses in file; expected lines " + std::string(kLayout));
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
