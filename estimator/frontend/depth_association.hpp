// Depth of a feature from the registered depth image (CV_16UC1, mm along the optical axis).
// Rule: the median of the valid pixels of the 3x3 patch centred at the rounded uv, where valid
// means non-zero and inside [min_m, max_m]; at least 3 valid pixels are needed, else 0. For an
// even count the upper of the two middle values is taken (deterministic, no averaging across a
// depth edge). The median keeps one side of a depth discontinuity instead of blending.
#pragma once

#include <opencv2/core.hpp>

namespace gf {

/// Depth in metres at pixel uv, or 0 when there is no valid depth (see the rule above).
double depthAt(const cv::Mat& depth_mm, const cv::Point2f& uv, double min_m, double max_m);

}  // namespace gf
