#include "estimator/init/visual_init.hpp"

#include <cmath>

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace gf {
namespace {

// T_cb_ca (points of camera a to camera b) by PnP on the depth points of frame a.
bool relativePose(const FeatureManager& fm, FrameId a, FrameId b, const VisualInitOptions& o,
                  Pose* T_cb_ca) {
  std::vector<cv::Point3f> obj;
  std::vector<cv::Point2f> img;
  for (const auto& kv : fm.landmarks()) {
    const LandmarkObs* oa = kv.second.find(a);
    const LandmarkObs* ob = oa ? kv.second.find(b) : nullptr;
    if (!ob || oa->depth_m <= 0) continue;
    const Eigen::Vector3d P = oa->xy1 * oa->depth_m;
    obj.emplace_back(static_cast<float>(P.x()), static_cast<float>(P.y()), static_cast<float>(P.z()));
    img.emplace_back(static_cast<float>(ob->xy1.x()), static_cast<float>(ob->xy1.y()));
  }
  if (static_cast<int>(obj.size()) < o.min_points) return false;
  cv::Mat rvec, tvec, inl;
  const cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
  const bool ok = cv::solvePnPRansac(obj, img, K, cv::noArray(), rvec, tvec, false, 100,
                                     static_cast<float>(o.ransac_px / 600.0), 0.99, inl,
                                     cv::SOLVEPNP_ITERATIVE);
  if (!ok || inl.rows < o.min_points / 2) return false;
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  Eigen::Vector3d te;
  cv::cv2eigen(R, Re);
  cv::cv2eigen(tvec, te);
  *T_cb_ca = Pose(Eigen::Quaterniond(Re), te);
  return true;
}

Eigen::Vector3d solveGyroBias(const Window& w, const std::vector<Pose>& T_c0_i) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t k = 1; k < w.size(); ++k) {
    const ImuPreintegration& pre = *w[k].imu;
    const Eigen::Quaterniond q_ij = T_c0_i[k - 1].q.conjugate() * T_c0_i[k].q;
    const Eigen::Matrix3d J = pre.jacobian().block<3, 3>(ImuIdx::R, ImuIdx::BG);
    const Eigen::Vector3d r = 2.0 * (pre.deltaQ().conjugate() * q_ij).vec();
    A += J.transpose() * J;
    b += J.transpose() * r;
  }
  return w[1].imu->linearizedBg() + A.ldlt().solve(b);
}

Eigen::Matrix<double, 3, 2> tangentBasis(const Eigen::Vector3d& g) {
  const Eigen::Vector3d a = g.normalized();
  Eigen::Vector3d tmp(0, 0, 1);
  if (std::abs(a.dot(tmp)) > 0.9) tmp = Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d b = (tmp - a * a.dot(tmp)).normalized();
  Eigen::Matrix<double, 3, 2> B;
  B.col(0) = b;
  B.col(1) = a.cross(b);
  return B;
}

// Least squares for velocities (c0 frame) and gravity. With fixed_g: g = g0 + B w (2 dof).
Eigen::VectorXd alignment(const Window& w, const std::vector<Pose>& T, const Eigen::Vector3d* g0) {
  const int n = static_cast<int>(w.size());
  const int ng = g0 ? 2 : 3;
  const int dim = 3 * n + ng;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(dim, dim);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(dim);
  Eigen::Matrix<double, 3, 2> B = g0 ? tangentBasis(*g0) : Eigen::Matrix<double, 3, 2>::Zero();
  for (int k = 1; k < n; ++k) {
    const ImuPreintegration& pre = *w[static_cast<std::size_t>(k)].imu;
    const double dt = pre.sumDt();
    const Eigen::Matrix3d Rt = T[static_cast<std::size_t>(k - 1)].R().transpose();
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(6, 6 + 3);  // [v_i v_j g]
    Eigen::VectorXd r(6);
    H.block<3, 3>(0, 0) = Rt * dt;
    H.block<3, 3>(0, 6) = 0.5 * dt * dt * Rt;
    r.head<3>() = Rt * (T[static_cast<std::size_t>(k)].p - T[static_cast<std::size_t>(k - 1)].p) - pre.deltaP();
    H.block<3, 3>(3, 0) = -Rt;
    H.block<3, 3>(3, 3) = Rt;
    H.block<3, 3>(3, 6) = -dt * Rt;
    r.tail<3>() = pre.deltaV();
    Eigen::MatrixXd Hx(6, 6 + ng);
    Hx.leftCols(6) = H.leftCols(6);
    if (g0) {
      Hx.rightCols(2) = H.rightCols(3) * B;
      r -= H.rightCols(3) * (*g0);
    } else {
      Hx.rightCols(3) = H.rightCols(3);
    }
    const Eigen::MatrixXd HtH = Hx.transpose() * Hx;
    const Eigen::VectorXd Htr = Hx.transpose() * r;
    const int o = 3 * (k - 1);
    A.block(o, o, 6, 6) += HtH.topLeftCorner(6, 6);
    A.block(o, 3 * n, 6, ng) += HtH.topRightCorner(6, ng);
    A.block(3 * n, o, ng, 6) += HtH.bottomLeftCorner(ng, 6);
    A.block(3 * n, 3 * n, ng, ng) += HtH.bottomRightCorner(ng, ng);
    b.segment(o, 6) += Htr.head(6);
    b.tail(ng) += Htr.tail(ng);
  }
  return A.ldlt().solve(b);
}

}  // namespace

VisualInitResult visualInit(Window& w, const FeatureManager& fm, const Pose& T_i_c,
                            const VisualInitOptions& o) {
  VisualInitResult res;
  const std::size_t n = w.size();
  std::vector<Pose> T_c0_c(n);
  for (std::size_t k = 1; k < n; ++k) {
    Pose T_ck_cp;
    if (!w[k].imu || !relativePose(fm, w[k - 1].id, w[k].id, o, &T_ck_cp)) {
      res.reason = "pnp_failed";
      return res;
    }
    T_c0_c[k] = T_c0_c[k - 1] * T_ck_cp.inverse();
  }
  std::vector<Pose> T_c0_i(n);
  for (std::size_t k = 0; k < n; ++k) T_c0_i[k] = T_c0_c[k] * T_i_c.inverse();
  res.bg = solveGyroBias(w, T_c0_i);
  for (std::size_t k = 1; k < n; ++k) w[k].imu->repropagate(Eigen::Vector3d::Zero(), res.bg);
  Eigen::VectorXd x = alignment(w, T_c0_i, nullptr);
  Eigen::Vector3d g = x.tail<3>();
  res.gravity_norm_raw = g.norm();
  if (!std::isfinite(g.norm()) || std::abs(g.norm() - o.gravity) > o.max_gravity_err) {
    res.reason = "gravity_norm";
    return res;
  }
  for (int it = 0; it < 4; ++it) {
    g = g.normalized() * o.gravity;
    x = alignment(w, T_c0_i, &g);
    g = (g + tangentBasis(g) * x.tail<2>()).normalized() * o.gravity;
  }
  const Eigen::Quaterniond R_w_c0 =
      Eigen::Quaterniond::FromTwoVectors(g, Eigen::Vector3d(0, 0, -1)).normalized();
  for (std::size_t k = 0; k < n; ++k) {
    res.T_w_i.push_back(Pose(R_w_c0, Eigen::Vector3d::Zero()) * T_c0_i[k]);
    res.v_w.push_back(R_w_c0 * x.segment<3>(3 * static_cast<int>(k)));
  }
  res.ok = true;
  return res;
}

}  // namespace gf
