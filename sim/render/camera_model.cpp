// RGB-D camera sensor model. See camera_model.hpp.
#include "sim/render/camera_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace gf::sim {
namespace {

unsigned char toByte(float v) {
  return static_cast<unsigned char>(std::clamp(v + 0.5f, 0.0f, 255.0f));
}

// Standard normal quantiles at p = (i + 0.5) / 65536: Newton's method on the CDF
// Phi(x) = erfc(-x / sqrt 2) / 2, each entry starting from its neighbour.
std::vector<float> makeNormalQuantiles() {
  constexpr int kN = 65536;
  std::vector<float> q(kN);
  double x = -4.3;
  for (int i = 0; i < kN / 2; ++i) {
    const double p = (i + 0.5) / kN;
    for (int it = 0; it < 50; ++it) {
      const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
      const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * 3.14159265358979323846);
      const double step = (cdf - p) / pdf;
      x -= step;
      if (std::abs(step) < 1e-10) break;
    }
    q[static_cast<size_t>(i)] = static_cast<float>(x);
    q[static_cast<size_t>(kN - 1 - i)] = static_cast<float>(-x);  // symmetry
  }
  return q;
}

const std::vector<float>& normalQuantiles() {
  static const std::vector<float> table = makeNormalQuantiles();  // immutable, built once
  return table;
}

}  // namespace

CameraSensorModel::CameraSensorModel(const CameraConfig& cfg, std::uint64_t seed)
    : CameraSensorModel(cfg, seed, CameraNoiseOptions{}) {}

CameraSensorModel::CameraSensorModel(const CameraConfig& cfg, std::uint64_t seed,
                                     const CameraNoiseOptions& opt)
    : cfg_(cfg), opt_(opt), rng_(seed), quantiles_(normalQuantiles().data()) {
  if (opt_.electrons_per_dn <= 0 || opt_.max_auto_gain < 1)
    throw std::invalid_argument("CameraSensorModel: electrons_per_dn > 0, max_auto_gain >= 1");
}

gf::RgbdFrame CameraSensorModel::apply(gf::TimeNs t, const cv::Mat& rgb_bgr8,
                                       const cv::Mat& depth_m32f) {
  if (rgb_bgr8.type() != CV_8UC3 || depth_m32f.type() != CV_32FC1 ||
      rgb_bgr8.size() != depth_m32f.size())
    throw std::invalid_argument("CameraSensorModel: need CV_8UC3 rgb and CV_32FC1 depth, same size");
  if (!(cfg_.exposure_gain > 0))
    throw std::invalid_argument("CameraSensorModel: exposure_gain must be > 0");
  gf::RgbdFrame frame;
  frame.t_ns = t;
  frame.rgb = applyRgb(rgb_bgr8);
  frame.depth = applyDepth(depth_m32f);
  return frame;
}

// Per channel: collected signal s = radiance * g (DN at unity gain), noise variance
// s / electrons_per_dn (shot) + read^2, amplified by the auto-exposure gain. Mean and std
// depend only on the input grey level: tabulated per frame.
cv::Mat CameraSensorModel::applyRgb(const cv::Mat& rgb_bgr8) {
  const double g = cfg_.exposure_gain;
  const double amp = std::clamp(1.0 / g, 1.0, opt_.max_auto_gain);
  const double read_var = cfg_.rgb_noise_std * cfg_.rgb_noise_std;
  float mean[256], sigma[256];
  for (int v = 0; v < 256; ++v) {
    const double s = v * g;
    mean[v] = static_cast<float>(amp * s);
    sigma[v] = static_cast<float>(amp * std::sqrt(s / opt_.electrons_per_dn + read_var));
  }
  cv::Mat out(rgb_bgr8.size(), CV_8UC3);
  for (int r = 0; r < rgb_bgr8.rows; ++r) {
    const unsigned char* src = rgb_bgr8.ptr<unsigned char>(r);
    unsigned char* dst = out.ptr<unsigned char>(r);
    for (int i = 0; i < rgb_bgr8.cols * 3; ++i)
      dst[i] = toByte(mean[src[i]] + sigma[src[i]] * gaussian());
  }
  return out;
}

cv::Mat CameraSensorModel::applyDepth(const cv::Mat& depth_m32f) {
  cv::Mat out(depth_m32f.size(), CV_16UC1);
  const float z_min = static_cast<float>(cfg_.depth_min_m);
  const float z_max = static_cast<float>(cfg_.depth_max_m);
  const float coeff = static_cast<float>(cfg_.depth_noise_coeff);
  for (int r = 0; r < depth_m32f.rows; ++r) {
    const float* src = depth_m32f.ptr<float>(r);
    std::uint16_t* dst = out.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m32f.cols; ++c) {
      const float z = src[c];
      dst[c] = 0;
      if (!(z >= z_min && z <= z_max)) continue;  // also NaN
      if (cfg_.depth_edge_dropout && isEdge(depth_m32f, r, c) &&
          uniform() < opt_.edge_dropout_prob)
        continue;
      const float mm = 1000.0f * (z + coeff * z * z * gaussian());
      dst[c] = static_cast<std::uint16_t>(std::clamp(mm + 0.5f, 1.0f, 65535.0f));
    }
  }
  return out;
}

// True when a 4-neighbour's depth differs by more than edge_jump_rel * z.
bool CameraSensorModel::isEdge(const cv::Mat& depth_m32f, int r, int c) const {
  const float* row = depth_m32f.ptr<float>(r);
  const float z = row[c];
  const float jump = static_cast<float>(opt_.edge_jump_rel) * z;
  auto differs = [&](float n) { return std::abs(n - z) > jump; };
  if (c > 0 && differs(row[c - 1])) return true;
  if (c + 1 < depth_m32f.cols && differs(row[c + 1])) return true;
  if (r > 0 && differs(depth_m32f.ptr<float>(r - 1)[c])) return true;
  return r + 1 < depth_m32f.rows && differs(depth_m32f.ptr<float>(r + 1)[c]);
}

float CameraSensorModel::gaussian() {
  if (slices_left_ == 0) {
    bits_ = rng_();
    slices_left_ = 4;
  }
  const auto index = static_cast<size_t>(bits_ & 0xFFFFu);
  bits_ >>= 16;
  --slices_left_;
  return quantiles_[index];
}

double CameraSensorModel::uniform() {
  return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);  // 2^-53
}

}  // namespace gf::sim
