#include "estimator/gnss/rinex_common.hpp"

#include <climits>
#include <cmath>
#include <cstdlib>

namespace gf::gnss {

bool LineReader::next(std::string& line) {
  if (!std::getline(in_, line)) return false;
  ++line_no_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::string LineReader::require(const char* what) {
  std::string line;
  if (!next(line)) {
    ++line_no_;
    fail(std::string("unexpected end of file (expected ") + what + ")");
  }
  return line;
}

void LineReader::fail(const std::string& msg) const {
  throw RinexError(name_ + ":" + std::to_string(line_no_) + ": " + msg);
}

std::string field(const std::string& line, std::size_t pos, std::size_t len) {
  if (pos >= line.size()) return {};
  return line.substr(pos, len);
}

bool blankField(const std::string& line, std::size_t pos, std::size_t len) {
  return field(line, pos, len).find_first_not_of(' ') == std::string::npos;
}

double parseDouble(const LineReader& r, const std::string& line, std::size_t pos, std::size_t len,
                   double blank_value) {
  std::string f = field(line, pos, len);
  if (f.find_first_not_of(' ') == std::string::npos) return blank_value;
  for (char& c : f)
    if (c == 'D' || c == 'd') c = 'E';
  const char* begin = f.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  while (end && *end == ' ') ++end;
  if (end == begin || (end && *end != '\0'))
    r.fail("malformed number '" + f + "' in columns " + std::to_string(pos + 1) + "-" +
           std::to_string(pos + len));
  if (!std::isfinite(v))
    r.fail("expected a finite number, got '" + f + "' in columns " + std::to_string(pos + 1) + "-" +
           std::to_string(pos + len));
  return v;
}

int parseInt(const LineReader& r, const std::string& line, std::size_t pos, std::size_t len,
             int blank_value) {
  const std::string f = field(line, pos, len);
  if (f.find_first_not_of(' ') == std::string::npos) return blank_value;
  const char* begin = f.c_str();
  char* end = nullptr;
  const long v = std::strtol(begin, &end, 10);
  while (end && *end == ' ') ++end;
  if (end == begin || (end && *end != '\0'))
    r.fail("malformed integer '" + f + "' in columns " + std::to_string(pos + 1) + "-" +
           std::to_string(pos + len));
  if (v < INT_MIN || v > INT_MAX)
    r.fail("integer '" + f + "' out of range in columns " + std::to_string(pos + 1) + "-" +
           std::to_string(pos + len));
  return static_cast<int>(v);
}

std::string headerLabel(const std::string& line) {
  std::string l = field(line, 60, 20);
  while (!l.empty() && l.back() == ' ') l.pop_back();
  return l;
}

void rejectGzip(std::istream& in, const std::string& name) {
  const int c0 = in.peek();
  if (c0 != 0x1f) return;
  in.get();
  const int c1 = in.peek();
  in.unget();
  if (c1 == 0x8b)
    throw RinexError(name + ":1: gzip-compressed file: decompress it first (gunzip -k)");
}

}  // namespace gf::gnss
