#include "estimator/frontend/depth_association.hpp"

#include <algorithm>
#include <cmath>

namespace gf {

double depthAt(const cv::Mat& depth_mm, const cv::Point2f& uv, double min_m, double max_m) {
  if (depth_mm.empty() || depth_mm.type() != CV_16UC1) return 0.0;
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return 0.0;
  const int u0 = static_cast<int>(std::lround(uv.x));
  const int v0 = static_cast<int>(std::lround(uv.y));
  const double min_mm = min_m * 1000.0, max_mm = max_m * 1000.0;
  int vals[9];
  int n = 0;
  for (int v = v0 - 1; v <= v0 + 1; ++v) {
    if (v < 0 || v >= depth_mm.rows) continue;
    const auto* row = depth_mm.ptr<std::uint16_t>(v);
    for (int u = u0 - 1; u <= u0 + 1; ++u) {
      if (u < 0 || u >= depth_mm.cols) continue;
      const int d = row[u];
      if (d != 0 && d >= min_mm && d <= max_mm) vals[n++] = d;
    }
  }
  if (n < 3) return 0.0;
  std::nth_element(vals, vals + n / 2, vals + n);
  return vals[n / 2] * 1e-3;
}

}  // namespace gf
