// Shared helpers of the RINEX readers: a line cursor that knows file:line, fixed-column field
// parsing (Fortran 'D' exponents accepted), and the error type.
#pragma once

#include <istream>
#include <string>

#include "estimator/io/strict_yaml.hpp"

namespace gf::gnss {

/// Malformed or unsupported RINEX input; the message starts with "file:line: ".
class RinexError : public InputError {
 public:
  using InputError::InputError;
};

/// Reads lines and remembers where it is, for error messages.
class LineReader {
 public:
  LineReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
  /// Next line without trailing '\r'; false at end of file.
  bool next(std::string& line);
  /// Next line; throws RinexError "unexpected end of file" (with `what`) at EOF.
  std::string require(const char* what);
  int lineNumber() const { return line_no_; }
  const std::string& name() const { return name_; }
  [[noreturn]] void fail(const std::string& msg) const;

 private:
  std::istream& in_;
  std::string name_;
  int line_no_ = 0;
};

/// Characters [pos, pos+len) of a line (shorter or empty past its end).
std::string field(const std::string& line, std::size_t pos, std::size_t len);
/// True when the field holds only blanks.
bool blankField(const std::string& line, std::size_t pos, std::size_t len);
/// Floating-point field; blank gives `blank_value`; anything unparsable throws via `r.fail`.
double parseDouble(const LineReader& r, const std::string& line, std::size_t pos, std::size_t len,
                   double blank_value = 0.0);
/// Integer field; blank gives `blank_value`.
int parseInt(const LineReader& r, const std::string& line, std::size_t pos, std::size_t len,
             int blank_value = 0);
/// The header label in columns 61-80, trimmed.
std::string headerLabel(const std::string& line);
/// Throws a RinexError when the stream starts with the gzip magic bytes.
void rejectGzip(std::istream& in, const std::string& name);

}  // namespace gf::gnss
