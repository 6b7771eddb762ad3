// Cross-checks of the alignment against independent computations.
#include "scenarios/eval/alignment.hpp"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace gf::eval {
namespace {

using Points = std::vector<Eigen::Vector3d>;

double cost(const Points& est, const Points& gt, const Sim3& S) {
  double c = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) c += (gt[i] - S.apply(est[i])).squaredNorm();
  return c;
}

/// Random cloud, and its image under a known similarity plus noise.
void makeClouds(std::uint64_t seed, double noise, double scale, Points& est, Points& gt) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
  const Eigen::Vector3d t(n(rng), n(rng), n(rng));
  est.clear();
  gt.clear();
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d p(3 * n(rng), 3 * n(rng), n(rng));
    est.push_back(p);
    gt.push_back(scale * (q * p) + t + noise * Eigen::Vector3d(n(rng), n(rng), n(rng)));
  }
}

Eigen::Matrix3Xd toMatrix(const Points& p) {
  Eigen::Matrix3Xd m(3, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) m.col(i) = p[i];
  return m;
}

TEST(Alignment, UmeyamaMatchesEigenUmeyama) {
  for (bool with_scale : {false, true}) {
    Points est, gt;
    makeClouds(11, 0.05, 1.7, est, gt);
    const Sim3 S = umeyama(est, gt, with_scale);
    const Eigen::Matrix4d E = Eigen::umeyama(toMatrix(est), toMatrix(gt), with_scale);
    const double s_eigen = E.block<3, 1>(0, 0).norm();
    EXPECT_NEAR(S.s, s_eigen, 1e-9);
    EXPECT_LT((S.s * S.R - E.block<3, 3>(0, 0)).norm(), 1e-9);
    EXPECT_LT((S.t - E.block<3, 1>(0, 3)).norm(), 1e-9);
    EXPECT_NEAR(S.R.determinant(), 1.0, 1e-12);
  }
}

TEST(Alignment, UmeyamaIsALocalMinimumOfTheCost) {
  Points est, gt;
  makeClouds(5, 0.1, 1.0, est, gt);
  const Sim3 S = umeyama(est, gt, false);
  const double c0 = cost(est, gt, S);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1e-3);
  for (int k = 0; k < 200; ++k) {
    Sim3 P = S;
    P.R = expSO3(Eigen::Vector3d(n(rng), n(rng), n(rng))).toRotationMatrix() * S.R;
    P.t += Eigen::Vector3d(n(rng), n(rng), n(rng));
    EXPECT_GE(cost(est, gt, P), c0 - 1e-12);
  }
}

TEST(Alignment, UmeyamaExactOnThreePoints) {
  // Closed form: a right triangle rotated 90° about z and shifted; unique rigid solution.
  const Points est{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  const Points gt{{5, 5, 1}, {5, 6, 1}, {3, 5, 1}};
  const Sim3 S = umeyama(est, gt, false);
  Eigen::Matrix3d Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_LT((S.R - Rz90).norm(), 1e-12);
  EXPECT_LT((S.t - Eigen::Vector3d(5, 5, 1)).norm(), 1e-12);
}

TEST(Alignment, PosYawMatchesBruteForceYawSearch) {
  Points est, gt;
  makeClouds(21, 0.2, 1.0, est, gt);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n(0.0, 0.3);
  for (std::size_t i = 0; i < est.size(); ++i)  // yaw 0.9 rad + shift + noise
    gt[i] = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()) * est[i] + Eigen::Vector3d(1, -2, 0.3) +
            Eigen::Vector3d(n(rng), n(rng), n(rng));
  const Sim3 S = alignPosYaw(est, gt);
  // Brute force: for each yaw the best translation is the centroid difference.
  double best_cost = INFINITY, best_yaw = 0.0;
  for (int k = 0; k < 360000; ++k) {
    const double yaw = -M_PI + 2 * M_PI * k / 360000.0;
    Sim3 P;
    P.R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Eigen::Vector3d mu_e = Eigen::Vector3d::Zero(), mu_g = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < est.size(); ++i) {
      mu_e += est[i] / est.size();
      mu_g += gt[i] / gt.size();
    }
    P.t = mu_g - P.R * mu_e;
    const double c = cost(est, gt, P);
    if (c < best_cost) {
      best_cost = c;
      best_yaw = yaw;
    }
  }
  EXPECT_NEAR(std::atan2(S.R(1, 0), S.R(0, 0)), best_yaw, 2e-5);
  EXPECT_LE(cost(est, gt, S), best_cost + 1e-9);
  EXPECT_NEAR(S.R(2, 2), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(S.s, 1.0);
}

}  // namespace
}  // namespace gf::eval
