// A one-line progress bar on stderr; silent when stderr is not a terminal or when disabled.
#pragma once

#include <string>

namespace gf {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled);
  ~ProgressBar();
  void update(double fraction, const std::string& note = "");  // fraction in [0, 1]
  void done();

 private:
  std::string label_;
  bool enabled_;
  int last_pct_ = -1;
};

}  // namespace gf
