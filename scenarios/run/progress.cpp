#include "scenarios/run/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace gf {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled && isatty(fileno(stderr))) {}

ProgressBar::~ProgressBar() { done(); }

void ProgressBar::update(double fraction, const std::string& note) {
  if (!enabled_) return;
  const int pct = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (pct == last_pct_) return;
  last_pct_ = pct;
  const int width = 30, filled = pct * width / 100;
  std::fprintf(stderr, "\r%s [%s%s] %3d%% %s", label_.c_str(), std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), pct, note.c_str());
  std::fflush(stderr);
}

void ProgressBar::done() {
  if (!enabled_ || last_pct_ < 0) return;
  std::fprintf(stderr, "\n");
  last_pct_ = -1;
}

}  // namespace gf
