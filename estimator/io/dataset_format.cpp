#include "estimator/io/dataset_format.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "estimator/io/strict_yaml.hpp"

namespace gf::dataset {
namespace {

std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = s.find(',', start);
    out.push_back(s.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) return out;
    start = c + 1;
  }
}

bool getLine(std::ifstream& in, std::string& s) {
  if (!std::getline(in, s)) return false;
  if (!s.empty() && s.back() == '\r') s.pop_back();  // tolerate CRLF files
  return true;
}

}  // namespace

std::string formatDouble(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("dataset: cannot store a non-finite number");
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  if (r.ec != std::errc()) throw std::runtime_error("dataset: number formatting failed");
  return std::string(buf, r.ptr);
}

std::string imageName(TimeNs t_ns) { return std::to_string(t_ns) + ".png"; }

bool parseImageName(const std::string& name, TimeNs& t_ns) {
  const std::string ext = ".png";
  if (name.size() <= ext.size() || name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
    return false;
  const std::string stem = name.substr(0, name.size() - ext.size());
  const std::size_t digits_from = stem[0] == '-' ? 1 : 0;
  if (stem.size() == digits_from) return false;
  for (std::size_t i = digits_from; i < stem.size(); ++i)
    if (stem[i] < '0' || stem[i] > '9') return false;
  const auto r = std::from_chars(stem.data(), stem.data() + stem.size(), t_ns);
  return r.ec == std::errc() && r.ptr == stem.data() + stem.size();
}

CsvReader::CsvReader(const std::string& path, const std::string& label, const std::string& header)
    : in_(path), label_(label), columns_(splitCommas(header)) {
  if (!in_) throw InputError(label_ + ": cannot open file");
  std::string first;
  if (!getLine(in_, first)) fail("empty file, expected the header '" + header + "'");
  if (first != header) fail("expected the header '" + header + "', got '" + first + "'");
}

bool CsvReader::next() {
  std::string s;
  if (!getLine(in_, s)) return false;
  ++line_;
  if (s.empty()) fail("blank line, expected " + std::to_string(columns_.size()) + " fields");
  fields_ = splitCommas(s);
  if (fields_.size() != columns_.size())
    fail("expected " + std::to_string(columns_.size()) + " comma-separated fields (" +
         [this] {
           std::string h;
           for (const auto& c : columns_) h += (h.empty() ? "" : ",") + c;
           return h;
         }() +
         "), got " + std::to_string(fields_.size()));
  return true;
}

std::int64_t CsvReader::int64At(std::size_t col) const {
  const std::string& f = fields_.at(col);
  std::int64_t v = 0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size())
    fail("field '" + columns_.at(col) + "': expected an integer, got '" + f + "'");
  return v;
}

double CsvReader::doubleAt(std::size_t col) const {
  const std::string& f = fields_.at(col);
  double v = 0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size())
    fail("field '" + columns_.at(col) + "': expected a number, got '" + f + "'");
  if (!std::isfinite(v))
    fail("field '" + columns_.at(col) + "': expected a finite number, got '" + f + "'");
  return v;
}

void CsvReader::fail(const std::string& what) const {
  throw InputError(label_ + ":" + std::to_string(line_) + ": " + what);
}

}  // namespace gf::dataset
