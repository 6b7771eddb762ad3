// Pinhole camera with optional lens distortion, built from gf::CameraIntrinsics.
//   distortion "none"        : no coefficients
//   distortion "radtan"      : k1 k2 p1 p2 [k3]   (OpenCV plumb-bob, as cv::projectPoints)
//   distortion "equidistant" : k1 k2 k3 k4        (OpenCV fisheye, as cv::fisheye::projectPoints)
// Pixel convention: OpenCV (origin at the centre of the top-left pixel, u right, v down).
// Camera frame: optical (x right, y down, z forward).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "estimator/types/calibration.hpp"

namespace gf {

class CameraModel {
 public:
  enum class Distortion { None, RadTan, Equidistant };

  /// Throws std::invalid_argument on an unknown distortion name, a wrong coefficient count,
  /// non-positive focal lengths or image size.
  explicit CameraModel(const CameraIntrinsics& intr);

  /// Camera-frame point (m) -> distorted pixel. Requires p_c.z() > 0; returns (NaN, NaN)
  /// otherwise (so inImage() is false for it).
  Eigen::Vector2d project(const Eigen::Vector3d& p_c) const;
  /// Distorted pixel -> undistorted normalized-plane point (x, y, 1) (z = 1, not unit norm).
  Eigen::Vector3d unproject(const Eigen::Vector2d& uv) const;
  /// unproject() for each point, same order.
  std::vector<Eigen::Vector3d> unprojectAll(const std::vector<cv::Point2f>& uv) const;

  /// Undistorted normalized (x, y) -> distorted normalized (x_d, y_d).
  Eigen::Vector2d distort(const Eigen::Vector2d& xy) const;
  /// Inverse of distort() (Newton iterations, converged to < 1e-12 in normalized units).
  Eigen::Vector2d undistort(const Eigen::Vector2d& xy_d) const;

  /// True when uv lies at least `border_px` pixels inside the image:
  /// border <= u <= width-1-border and the same for v. False for NaN.
  bool inImage(const Eigen::Vector2d& uv, double border_px = 0.0) const;
  bool inImage(const cv::Point2f& uv, double border_px = 0.0) const;

  double fx() const { return intr_.fx; }  // px
  double fy() const { return intr_.fy; }  // px
  double cx() const { return intr_.cx; }  // px
  double cy() const { return intr_.cy; }  // px
  int width() const { return intr_.width; }    // px
  int height() const { return intr_.height; }  // px
  Distortion distortionType() const { return type_; }
  const CameraIntrinsics& intrinsics() const { return intr_; }

 private:
  Eigen::Vector2d distortRadTan(const Eigen::Vector2d& xy, Eigen::Matrix2d* J) const;
  Eigen::Vector2d distortEquidistant(const Eigen::Vector2d& xy) const;
  Eigen::Vector2d undistortRadTan(const Eigen::Vector2d& xy_d) const;
  Eigen::Vector2d undistortEquidistant(const Eigen::Vector2d& xy_d) const;

  CameraIntrinsics intr_;
  Distortion type_ = Distortion::None;
  double k_[5] = {0, 0, 0, 0, 0};  // radtan: k1 k2 p1 p2 k3; equidistant: k1 k2 k3 k4 (k_[4]=0)
};

}  // namespace gf
