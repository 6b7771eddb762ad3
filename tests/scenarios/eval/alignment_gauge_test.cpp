// The ill-posed alignment test of evaluate() (EvalOptions::ill_posed_leverage_deg): a straight
// corridor leaves the se3 fit's roll free, the posyaw fit's yaw is still set by the length.
#include <cmath>

#include <gtest/gtest.h>

#include "scenarios/eval/trajectory_eval.hpp"

namespace gf::eval {
namespace {

/// 40 m along x with a 5 cm lateral wiggle; the estimate sinks 1 m over the run and wiggles
/// 0.2 m vertically (what a roll of the fit can trade against).
void corridor(std::vector<StampedPose>& gt, std::vector<StampedPose>& est) {
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i, x = 0.1 * i;
    const Eigen::Vector3d p(x, 0.05 * std::sin(0.5 * x), 0.0);
    gt.push_back({t, Pose(Eigen::Quaterniond::Identity(), p)});
    est.push_back({t, Pose(Eigen::Quaterniond::Identity(),
                           p + Eigen::Vector3d(0, 0, -0.025 * x + 0.2 * std::sin(0.5 * x)))});
  }
}

TEST(AlignmentGauge, StraightCorridorIsIllPosedUnderSe3NotPosyaw) {
  std::vector<StampedPose> gt, est;
  corridor(gt, est);
  EvalOptions o;
  o.align = AlignMode::SE3;
  const EvalResult se3 = evaluate(gt, est, o);
  EXPECT_TRUE(se3.alignment_ill_posed) << se3.rotation_leverage_deg;
  o.align = AlignMode::POSYAW;
  const EvalResult posyaw = evaluate(gt, est, o);
  EXPECT_FALSE(posyaw.alignment_ill_posed) << posyaw.rotation_leverage_deg;
  EXPECT_GT(posyaw.ate_trans_m.rmse, se3.ate_trans_m.rmse);  // se3 tilts the sink away
  EXPECT_TRUE(evaluate(gt, est, o).toJson()["alignment"].contains("ill_posed"));
}

TEST(AlignmentGauge, ALoopIsWellPosedUnderBoth) {
  std::vector<StampedPose> gt, est;
  for (int i = 0; i <= 600; ++i) {
    const double a = 2 * M_PI * i / 600.0;
    const Eigen::Vector3d p(3 * std::cos(a), 2 * std::sin(a), 0);
    gt.push_back({0.1 * i, Pose(Eigen::Quaterniond::Identity(), p)});
    est.push_back({0.1 * i, Pose(Eigen::Quaterniond::Identity(), p + Eigen::Vector3d(0.02 * std::sin(3 * a), 0, 0.01))});
  }
  for (AlignMode m : {AlignMode::SE3, AlignMode::POSYAW}) {
    EvalOptions o;
    o.align = m;
    const EvalResult r = evaluate(gt, est, o);
    EXPECT_FALSE(r.alignment_ill_posed) << toString(m) << " " << r.rotation_leverage_deg;
    EXPECT_LT(r.rotation_leverage_deg, 1.0);
  }
}

}  // namespace
}  // namespace gf::eval
