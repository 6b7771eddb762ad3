#include "estimator/frontend/fundamental_ransac.hpp"

#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace gf {
namespace {

struct Pairs {
  std::vector<Eigen::Vector3d> a, b;
  std::vector<bool> outlier;
};

// Random scene seen from two poses (rotation + translation); 0.1 px noise at focal 460;
// every 5th pair is an outlier displaced by 5..40 px in the second view.
Pairs makePairs(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uxy(-2.0, 2.0), uz(2.0, 8.0), off(5.0, 40.0), ang(0, 6.283);
  std::normal_distribution<double> noise(0.0, 0.1 / 460.0);
  const Eigen::Matrix3d R_b_a = Eigen::AngleAxisd(0.08, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
  const Eigen::Vector3d t_b_a(0.3, -0.05, 0.1);
  Pairs p;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d X(uxy(rng), uxy(rng), uz(rng));
    const Eigen::Vector3d Xb = R_b_a * X + t_b_a;
    Eigen::Vector3d a = X / X.z(), b = Xb / Xb.z();
    a.head<2>() += Eigen::Vector2d(noise(rng), noise(rng));
    b.head<2>() += Eigen::Vector2d(noise(rng), noise(rng));
    const bool out = i % 5 == 3;
    if (out) {
      const double d = off(rng) / 460.0, th = ang(rng);
      b.head<2>() += d * Eigen::Vector2d(std::cos(th), std::sin(th));
    }
    p.a.push_back(a);
    p.b.push_back(b);
    p.outlier.push_back(out);
  }
  return p;
}

TEST(FundamentalRansac, RejectsInjectedOutliers) {
  const Pairs p = makePairs(42, 150);
  const std::vector<unsigned char> in = fundamentalInliers(p.a, p.b, FundamentalRansacOptions{});
  ASSERT_EQ(in.size(), p.a.size());
  int kept_in = 0, kept_out = 0, n_in = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    n_in += !p.outlier[i];
    if (in[i]) (p.outlier[i] ? kept_out : kept_in)++;
  }
  // An outlier displaced along its epipolar line cannot be detected: allow a couple.
  EXPECT_LE(kept_out, 2);
  EXPECT_GE(kept_in, static_cast<int>(0.95 * n_in));
}

TEST(FundamentalRansac, DeterministicAndSmallSets) {
  const Pairs p = makePairs(3, 60);
  const FundamentalRansacOptions o;
  EXPECT_EQ(fundamentalInliers(p.a, p.b, o), fundamentalInliers(p.a, p.b, o));
  const std::vector<Eigen::Vector3d> few(p.a.begin(), p.a.begin() + 7), fewb(p.b.begin(), p.b.begin() + 7);
  const std::vector<unsigned char> all = fundamentalInliers(few, fewb, o);
  EXPECT_EQ(all, std::vector<unsigned char>(7, 1));
}

TEST(FundamentalRansac, AllInliersKept) {
  Pairs p = makePairs(11, 100);
  for (std::size_t i = 0; i < p.a.size(); ++i)
    if (p.outlier[i]) p.b[i] = p.a[i];  // drop outliers entirely: use only the clean ones below
  std::vector<Eigen::Vector3d> a, b;
  for (std::size_t i = 0; i < p.a.size(); ++i)
    if (!p.outlier[i]) {
      a.push_back(p.a[i]);
      b.push_back(p.b[i]);
    }
  const std::vector<unsigned char> in = fundamentalInliers(a, b, FundamentalRansacOptions{});
  int n = 0;
  for (unsigned char f : in) n += f;
  EXPECT_GE(n, static_cast<int>(a.size()) - 1);
}

}  // namespace
}  // namespace gf
