// RGB-D camera sensor model: turns a rendered (noise-free) RGB + metric depth pair into the
// frame a D435-like camera would deliver.
//
// RGB: the render is the scene radiance in grey levels at nominal exposure. The sensor
// collects radiance * exposure_gain (darkness < 1), with photon shot noise (Poisson, Gaussian
// approximation) and read noise (cfg.rgb_noise_std), then an auto-exposure analog gain
// min(1 / exposure_gain, max_auto_gain) amplifies signal and noise alike: a dark room gives a
// dark, grainy image, not a black one. Clamped and rounded to 8 bit.
// Depth: Gaussian noise with std depth_noise_coeff * z^2 (m), pixels whose true depth is out of
// [depth_min_m, depth_max_m] read 0 (invalid), optional dropout at depth discontinuities,
// quantised to CV_16UC1 millimetres.
// Deterministic: one std::mt19937_64 seeded at construction; same seed + inputs -> same frames.
// Noise is drawn by inverse-CDF lookup: each 16-bit slice of a 64-bit draw picks one of 65536
// equiprobable normal quantiles (4 normals per draw, tails cut at 4.4 sigma) - ~10x faster
// than std::normal_distribution, and the same with every standard library.
#pragma once

#include <cstdint>
#include <random>

#include <opencv2/core.hpp>

#include "estimator/types/measurements.hpp"
#include "sim/sim_config.hpp"

namespace gf::sim {

/// Sensor constants not in CameraConfig (defaults: a small global-shutter CMOS).
struct CameraNoiseOptions {
  double electrons_per_dn = 100.0;  // photo-electrons per grey level at unity gain, e-/DN
  double max_auto_gain = 4.0;       // auto-exposure analog gain limit, x
  double edge_jump_rel = 0.05;      // depth step to a 4-neighbour, relative to z, marking an edge
  double edge_dropout_prob = 0.6;   // probability that an edge pixel reads 0 (when enabled)
};

class CameraSensorModel {
 public:
  CameraSensorModel(const CameraConfig& cfg, std::uint64_t seed);
  CameraSensorModel(const CameraConfig& cfg, std::uint64_t seed, const CameraNoiseOptions& opt);

  /// rgb_bgr8: CV_8UC3 render; depth_m32f: CV_32FC1 planar depth, m (same size).
  /// Returns the frame stamped t (rgb CV_8UC3 BGR, depth CV_16UC1 mm, 0 = invalid).
  gf::RgbdFrame apply(gf::TimeNs t, const cv::Mat& rgb_bgr8, const cv::Mat& depth_m32f);

  /// Change the scene brightness factor at run time (darkness faults), unitless, > 0.
  void setExposureGain(double gain) { cfg_.exposure_gain = gain; }
  const CameraConfig& config() const { return cfg_; }

 private:
  cv::Mat applyRgb(const cv::Mat& rgb_bgr8);
  cv::Mat applyDepth(const cv::Mat& depth_m32f);
  bool isEdge(const cv::Mat& depth_m32f, int r, int c) const;
  float gaussian();   // standard normal (quantised to 65536 quantiles)
  double uniform();   // [0, 1)

  CameraConfig cfg_;
  CameraNoiseOptions opt_;
  std::mt19937_64 rng_;
  const float* quantiles_;  // 65536 standard normal quantiles (shared, immutable)
  std::uint64_t bits_ = 0;  // unused 16-bit slices of the last draw
  int slices_left_ = 0;
};

}  // namespace gf::sim
