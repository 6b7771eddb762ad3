#include "estimator/frontend/camera_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

namespace gf {

namespace {

constexpr int kMaxNewtonIters = 30;
constexpr double kNewtonTol = 1e-14;  // normalized units

CameraModel::Distortion parseDistortion(const CameraIntrinsics& in) {
  const std::size_t n = in.dist.size();
  if (in.distortion == "none") {
    for (double d : in.dist)
      if (d != 0.0) throw std::invalid_argument("CameraModel: 'none' with non-zero coefficients");
    return CameraModel::Distortion::None;
  }
  if (in.distortion == "radtan") {
    if (n != 4 && n != 5)
      throw std::invalid_argument("CameraModel: radtan needs 4 or 5 coefficients (k1 k2 p1 p2 [k3]), got " +
                                  std::to_string(n));
    return CameraModel::Distortion::RadTan;
  }
  if (in.distortion == "equidistant") {
    if (n != 4)
      throw std::invalid_argument("CameraModel: equidistant needs 4 coefficients (k1..k4), got " +
                                  std::to_string(n));
    return CameraModel::Distortion::Equidistant;
  }
  throw std::invalid_argument("CameraModel: unknown distortion '" + in.distortion +
                              "' (expected none, radtan or equidistant)");
}

}  // namespace

CameraModel::CameraModel(const CameraIntrinsics& intr) : intr_(intr) {
  if (!(intr.fx > 0) || !(intr.fy > 0))
    throw std::invalid_argument("CameraModel: focal lengths must be > 0");
  if (intr.width <= 0 || intr.height <= 0)
    throw std::invalid_argument("CameraModel: image size must be > 0");
  type_ = parseDistortion(intr);
  for (std::size_t i = 0; i < intr.dist.size() && i < 5; ++i) k_[i] = intr.dist[i];
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p_c) const {
  if (!(p_c.z() > 1e-12)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return Eigen::Vector2d(nan, nan);
  }
  const Eigen::Vector2d xd = distort(p_c.head<2>() / p_c.z());
  return Eigen::Vector2d(intr_.fx * xd.x() + intr_.cx, intr_.fy * xd.y() + intr_.cy);
}

Eigen::Vector3d CameraModel::unproject(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xd((uv.x() - intr_.cx) / intr_.fx, (uv.y() - intr_.cy) / intr_.fy);
  const Eigen::Vector2d xy = undistort(xd);
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0);
}

std::vector<Eigen::Vector3d> CameraModel::unprojectAll(const std::vector<cv::Point2f>& uv) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(uv.size());
  for (const cv::Point2f& p : uv) out.push_back(unproject(Eigen::Vector2d(p.x, p.y)));
  return out;
}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& xy) const {
  switch (type_) {
    case Distortion::RadTan: return distortRadTan(xy, nullptr);
    case Distortion::Equidistant: return distortEquidistant(xy);
    case Distortion::None: break;
  }
  return xy;
}

Eigen::Vector2d CameraModel::undistort(const Eigen::Vector2d& xy_d) const {
  switch (type_) {
    case Distortion::RadTan: return undistortRadTan(xy_d);
    case Distortion::Equidistant: return undistortEquidistant(xy_d);
    case Distortion::None: break;
  }
  return xy_d;
}

bool CameraModel::inImage(const Eigen::Vector2d& uv, double border_px) const {
  return uv.x() >= border_px && uv.y() >= border_px &&
         uv.x() <= intr_.width - 1 - border_px && uv.y() <= intr_.height - 1 - border_px;
}

bool CameraModel::inImage(const cv::Point2f& uv, double border_px) const {
  return inImage(Eigen::Vector2d(uv.x, uv.y), border_px);
}

// Plumb-bob, same formula as cv::projectPoints with (k1 k2 p1 p2 k3). J = d(xd)/d(xy).
Eigen::Vector2d CameraModel::distortRadTan(const Eigen::Vector2d& xy, Eigen::Matrix2d* J) const {
  const double k1 = k_[0], k2 = k_[1], p1 = k_[2], p2 = k_[3], k3 = k_[4];
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double rad = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const Eigen::Vector2d xd(x * rad + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
                           y * rad + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y);
  if (J) {
    const double drad_dr2 = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);
    const double drx = 2.0 * x * drad_dr2, dry = 2.0 * y * drad_dr2;
    (*J)(0, 0) = rad + x * drx + 2.0 * p1 * y + 6.0 * p2 * x;
    (*J)(0, 1) = x * dry + 2.0 * p1 * x + 2.0 * p2 * y;
    (*J)(1, 0) = y * drx + 2.0 * p1 * x + 2.0 * p2 * y;
    (*J)(1, 1) = rad + y * dry + 6.0 * p1 * y + 2.0 * p2 * x;
  }
  return xd;
}

// Kannala-Brandt / OpenCV fisheye: theta_d = theta (1 + k1 t^2 + k2 t^4 + k3 t^6 + k4 t^8).
Eigen::Vector2d CameraModel::distortEquidistant(const Eigen::Vector2d& xy) const {
  const double r = xy.norm();
  if (r < 1e-12) return xy;
  const double th = std::atan(r), t2 = th * th;
  const double thd = th * (1.0 + t2 * (k_[0] + t2 * (k_[1] + t2 * (k_[2] + t2 * k_[3]))));
  return xy * (thd / r);
}

// Newton iterations on distortRadTan(xy) = xy_d, started at xy_d.
Eigen::Vector2d CameraModel::undistortRadTan(const Eigen::Vector2d& xy_d) const {
  Eigen::Vector2d xy = xy_d;
  for (int it = 0; it < kMaxNewtonIters; ++it) {
    Eigen::Matrix2d J;
    const Eigen::Vector2d err = distortRadTan(xy, &J) - xy_d;
    const Eigen::Vector2d step = J.inverse() * err;
    xy -= step;
    if (step.norm() < kNewtonTol) break;
  }
  return xy;
}

// Scalar Newton iterations on theta_d(theta), then r = tan(theta).
Eigen::Vector2d CameraModel::undistortEquidistant(const Eigen::Vector2d& xy_d) const {
  const double thd = xy_d.norm();
  if (thd < 1e-12) return xy_d;
  double th = thd;
  for (int it = 0; it < kMaxNewtonIters; ++it) {
    const double t2 = th * th;
    const double f = th * (1.0 + t2 * (k_[0] + t2 * (k_[1] + t2 * (k_[2] + t2 * k_[3])))) - thd;
    const double df =
        1.0 + t2 * (3.0 * k_[0] + t2 * (5.0 * k_[1] + t2 * (7.0 * k_[2] + t2 * 9.0 * k_[3])));
    const double step = f / df;
    th -= step;
    if (std::abs(step) < kNewtonTol) break;
  }
  return xy_d * (std::tan(th) / thd);
}

}  // namespace gf
