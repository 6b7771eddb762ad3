#include "scenarios/eval/trajectory_eval.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf::eval {
namespace {

using Traj = std::vector<StampedPose>;

Eigen::Quaterniond rpy(double r, double p, double y) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()));
}

/// Circle of radius 5 m, 0.5 m/s, 10 Hz, with a gentle z wave and roll/pitch wobble (3-D).
Traj circle(double duration_s = 60.0, double rate_hz = 10.0) {
  Traj t;
  const double w = 0.1;  // rad/s
  for (int i = 0; i <= static_cast<int>(duration_s * rate_hz); ++i) {
    const double s = i / rate_hz;
    const Eigen::Vector3d p(5 * std::cos(w * s), 5 * std::sin(w * s), 0.3 * std::sin(0.5 * s));
    t.push_back({100.0 + s, Pose(rpy(0.05 * std::sin(s), 0.04 * std::cos(0.7 * s), w * s + M_PI / 2), p)});
  }
  return t;
}

Traj transformed(const Traj& in, const Sim3& S) {
  Traj out;
  for (const auto& sp : in) out.push_back({sp.t, S.apply(sp.T)});
  return out;
}

Sim3 makeSim3(const Eigen::Quaterniond& q, const Eigen::Vector3d& t, double s) {
  Sim3 S;
  S.R = q.toRotationMatrix();
  S.t = t;
  S.s = s;
  return S;
}

EvalOptions mode(AlignMode m) {
  EvalOptions o;
  o.align = m;
  return o;
}

TEST(TrajectoryEval, RigidTransformGivesZeroSe3Ate) {
  const Traj gt = circle();
  const Sim3 T = makeSim3(rpy(0.3, -0.2, 1.1), Eigen::Vector3d(4, -2, 1), 1.0);
  const EvalResult r = evaluate(gt, transformed(gt, T), mode(AlignMode::SE3));
  EXPECT_EQ(r.matched, gt.size());
  EXPECT_LT(r.ate_trans_m.rmse, 1e-9);
  EXPECT_LT(r.ate_rot_deg.max, 1e-5);
  // The alignment is T's inverse.
  EXPECT_LT((r.alignment.R - T.R.transpose()).norm(), 1e-9);
  EXPECT_LT((r.alignment.t + T.R.transpose() * T.t).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(r.alignment.s, 1.0);
}

TEST(TrajectoryEval, ScaledTransformNeedsSim3) {
  const Traj gt = circle();
  const Traj est = transformed(gt, makeSim3(rpy(0.1, 0.2, -0.7), Eigen::Vector3d(1, 2, 3), 0.5));
  const EvalResult sim3 = evaluate(gt, est, mode(AlignMode::SIM3));
  EXPECT_LT(sim3.ate_trans_m.rmse, 1e-9);
  EXPECT_LT(sim3.ate_rot_deg.max, 1e-5);
  EXPECT_NEAR(sim3.alignment.s, 2.0, 1e-9);
  const EvalResult se3 = evaluate(gt, est, mode(AlignMode::SE3));
  // A half-size circle fitted rigidly: errors near 2.5 m (radius difference).
  EXPECT_GT(se3.ate_trans_m.rmse, 2.0);
  EXPECT_LT(se3.ate_trans_m.rmse, 3.0);
}

TEST(TrajectoryEval, ConstantOffsetWithoutAlignment) {
  const Traj gt = circle();
  const Traj est = transformed(gt, makeSim3(Eigen::Quaterniond::Identity(), {0.3, 0.0, -0.4}, 1.0));
  const EvalResult r = evaluate(gt, est, mode(AlignMode::NONE));
  EXPECT_NEAR(r.ate_trans_m.rmse, 0.5, 1e-12);
  EXPECT_NEAR(r.ate_trans_m.mean, 0.5, 1e-12);
  EXPECT_NEAR(r.ate_trans_m.median, 0.5, 1e-12);
  EXPECT_NEAR(r.ate_trans_m.max, 0.5, 1e-12);
  EXPECT_NEAR(r.ate_trans_m.std, 0.0, 1e-9);
  EXPECT_LT(r.ate_rot_deg.max, 1e-6);
  // SE3 alignment removes it entirely.
  EXPECT_LT(evaluate(gt, est, mode(AlignMode::SE3)).ate_trans_m.rmse, 1e-9);
}

TEST(TrajectoryEval, PosYawRecoversYawAndTranslationOnly) {
  const Traj gt = circle();
  const Sim3 T = makeSim3(rpy(0, 0, 0.8), Eigen::Vector3d(-3, 7, 0.5), 1.0);
  const EvalResult r = evaluate(gt, transformed(gt, T), mode(AlignMode::POSYAW));
  EXPECT_LT(r.ate_trans_m.rmse, 1e-9);
  EXPECT_LT(r.ate_rot_deg.max, 1e-5);
  EXPECT_NEAR(r.toJson()["alignment"]["yaw_deg"].get<double>(), -0.8 * 180 / M_PI, 1e-7);
  // A roll in the transform cannot be absorbed by posyaw, but is by se3.
  const Traj tilted = transformed(gt, makeSim3(rpy(0.1, 0, 0.8), Eigen::Vector3d(-3, 7, 0.5), 1.0));
  EXPECT_GT(evaluate(gt, tilted, mode(AlignMode::POSYAW)).ate_rot_deg.mean, 5.0);
  EXPECT_LT(evaluate(gt, tilted, mode(AlignMode::SE3)).ate_trans_m.rmse, 1e-9);
}

TEST(TrajectoryEval, RotationErrorOfKnownPerturbation) {
  const Traj gt = circle();
  Traj est = gt;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (auto& sp : est) {
    const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    sp.T.q = sp.T.q * Eigen::Quaterniond(Eigen::AngleAxisd(3.0 * M_PI / 180, axis));
  }
  const EvalResult r = evaluate(gt, est, mode(AlignMode::NONE));
  EXPECT_NEAR(r.ate_rot_deg.min, 3.0, 1e-9);
  EXPECT_NEAR(r.ate_rot_deg.max, 3.0, 1e-9);
  EXPECT_NEAR(r.ate_rot_deg.rmse, 3.0, 1e-9);
  EXPECT_LT(r.ate_trans_m.max, 1e-12);
}

/// Straight line along x at 1 m/s, poses every 0.1 m, 20 m long.
Traj line() {
  Traj t;
  for (int i = 0; i <= 200; ++i) t.push_back({0.1 * i, Pose(Eigen::Quaterniond::Identity(), {0.1 * i, 0, 0})});
  return t;
}

TEST(TrajectoryEval, RpeOnStraightLineWithScaleError) {
  const Traj gt = line();
  Traj est = gt;
  for (auto& sp : est) sp.T.p *= 1.1;  // 10 % too long
  EvalOptions o = mode(AlignMode::NONE);
  o.rpe_distances = {1, 2, 5, 10, 25};
  o.rpe_deltas_s = {1.0};
  const EvalResult r = evaluate(gt, est, o);
  ASSERT_EQ(r.rpe.size(), 6u);
  const double expect_err[] = {0.1, 0.2, 0.5, 1.0};
  const std::size_t expect_count[] = {191, 181, 151, 101};  // starts with ≥ d of path ahead
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(r.rpe[k].trans_m.rmse, expect_err[k], 1e-9) << k;
    EXPECT_NEAR(r.rpe[k].trans_m.max, expect_err[k], 1e-9) << k;
    EXPECT_EQ(r.rpe[k].trans_m.count, expect_count[k]) << k;
    EXPECT_LT(r.rpe[k].rot_deg.max, 1e-9);
  }
  EXPECT_EQ(r.rpe[4].trans_m.count, 0u);  // 25 m > 20 m path: no pairs, reported as null
  EXPECT_TRUE(r.toJson()["rpe"][4]["translation_m"]["rmse"].is_null());
  EXPECT_EQ(r.rpe[5].unit, RpeUnit::Seconds);
  EXPECT_NEAR(r.rpe[5].trans_m.rmse, 0.1, 1e-9);  // 1 s at 1 m/s
  EXPECT_EQ(r.rpe[5].trans_m.count, 191u);
  // evo's all-pairs (nearest) rule finds the same pairs here; sim3 removes the scale error.
  // evo's all-pairs rule takes the pair nearest to 5 m within ±0.5 m: starts up to 15.5 m.
  o.rpe_pairing = RpePairing::Nearest;
  EXPECT_EQ(evaluate(gt, est, o).rpe[2].trans_m.count, 156u);
  EXPECT_NEAR(evaluate(gt, est, o).rpe[2].trans_m.min, 0.45, 1e-9);
  o.align = AlignMode::SIM3;
  EXPECT_LT(evaluate(gt, est, o).rpe[0].trans_m.max, 1e-9);
}

TEST(TrajectoryEval, InterpolatesGroundTruthAtEstimateTimes) {
  const Traj gt = circle(60.0, 100.0);
  Traj est;
  for (const auto& sp : circle(59.0, 100.0 / 7.0)) est.push_back({sp.t + 0.004, sp.T});
  // est poses are the circle at t, stamped t + 4 ms: interpolated gt differs by ≈ 4 ms of
  // motion (0.5 m/s · 0.004 s = 2 mm, plus the z wave).
  const EvalResult r = evaluate(gt, est, mode(AlignMode::NONE));
  EXPECT_EQ(r.matched, est.size());
  EXPECT_EQ(r.interpolated, est.size());
  EXPECT_NEAR(r.ate_trans_m.median, 0.002, 0.0006);
  // Path length against a fine numerical integral of the analytic speed.
  double length = 0.0;
  for (int k = 0; k < 600000; ++k) {
    const double s = (k + 0.5) * 1e-4;
    length += 1e-4 * std::hypot(0.5, 0.15 * std::cos(0.5 * s));
  }
  EXPECT_NEAR(r.gt_length_m, length, 1e-3);
}

TEST(TrajectoryEval, MaxDtLimitsMatches) {
  const Traj gt = circle();
  Traj est = gt;
  for (auto& sp : est) sp.t += 0.005;  // 5 ms late: all within max_dt of a gt sample
  EvalOptions o = mode(AlignMode::NONE);
  o.max_dt = 0.01;
  const EvalResult r = evaluate(gt, est, o);
  EXPECT_EQ(r.matched, gt.size());
  EXPECT_EQ(r.interpolated, gt.size() - 1);  // the last lies after the gt end: nearest
  for (auto& sp : est) sp.t += 0.045;  // 50 ms late: halfway between 10 Hz gt samples
  EXPECT_THROW(evaluate(gt, est, o), InputError);
  const double tail_t = gt.back().t;
  Traj outside;
  for (int i = 1; i <= 10; ++i) outside.push_back({tail_t + 0.02 * i, Pose()});
  try {
    evaluate(gt, outside, o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no overlap: only 0 of 10"), std::string::npos) << e.what();
  }
}

TEST(TrajectoryEval, BadOptionsAndDegenerateSim3Throw) {
  const Traj gt = circle();
  EvalOptions o;
  o.max_dt = 0.0;
  EXPECT_THROW(evaluate(gt, gt, o), InputError);
  o = EvalOptions{};
  o.rpe_distances = {1.0, -2.0};
  EXPECT_THROW(evaluate(gt, gt, o), InputError);
  Traj still = gt;
  for (auto& sp : still) sp.T.p.setZero();
  EXPECT_THROW(evaluate(gt, still, mode(AlignMode::SIM3)), InputError);
}

TEST(TrajectoryEval, ParseAlignMode) {
  EXPECT_EQ(parseAlignMode("se3"), AlignMode::SE3);
  EXPECT_EQ(parseAlignMode("SIM3"), AlignMode::SIM3);
  EXPECT_EQ(parseAlignMode("posyaw"), AlignMode::POSYAW);
  EXPECT_EQ(parseAlignMode("none"), AlignMode::NONE);
  EXPECT_THROW(parseAlignMode("se2"), InputError);
  for (AlignMode m : {AlignMode::SE3, AlignMode::SIM3, AlignMode::POSYAW, AlignMode::NONE})
    EXPECT_EQ(parseAlignMode(toString(m)), m);
}

TEST(TrajectoryEval, StatsFollowNumpyDefinitions) {
  const ErrorStats s = computeStats({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(computeStats({5.0, 1.0, 2.0}).median, 2.0);
  EXPECT_TRUE(std::isnan(computeStats({}).rmse));
}

TEST(TrajectoryEval, JsonAndTableCarryTheNumbers) {
  const Traj gt = circle();
  const Traj est = transformed(gt, makeSim3(Eigen::Quaterniond::Identity(), {0.3, 0.0, -0.4}, 1.0));
  const EvalResult r = evaluate(gt, est, mode(AlignMode::NONE));
  const nlohmann::json j = r.toJson();
  EXPECT_EQ(j["align"], "none");
  EXPECT_EQ(j["poses"]["matched"].get<std::size_t>(), gt.size());
  EXPECT_NEAR(j["ate"]["translation_m"]["rmse"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(j["rpe"].size(), 5u);
  const std::string table = r.table();
  EXPECT_NE(table.find("ATE translation [m]"), std::string::npos);
  EXPECT_NE(table.find("0.500000"), std::string::npos);
  EXPECT_NE(table.find("RPE 10 m trans [m]"), std::string::npos);
}

}  // namespace
}  // namespace gf::eval

namespace gf::eval {
namespace {

/// A parked robot: position noise of 1 mm, orientation noise of 0.2 deg, estimate in a frame
/// rotated by 70 deg yaw about a far point.
Traj parked(std::uint64_t seed, double noise_m, double noise_rad) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Traj t;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(2.0 + noise_m * n(rng), -1.0 + noise_m * n(rng), 0.1 + noise_m * n(rng));
    t.push_back({0.1 * i, Pose(rpy(noise_rad * n(rng), noise_rad * n(rng), 0.4 + noise_rad * n(rng)), p)});
  }
  return t;
}

TEST(TrajectoryEval, ParkedRobotRotationComesFromOrientations) {
  const Traj gt = parked(1, 0.0, 0.0);
  const Sim3 frame = makeSim3(rpy(0, 0, 70 * M_PI / 180), Eigen::Vector3d(3, 1, 0), 1.0);
  const Traj est = transformed(parked(2, 0.001, 0.2 * M_PI / 180), frame);
  for (AlignMode m : {AlignMode::SE3, AlignMode::POSYAW}) {
    const EvalResult r = evaluate(gt, est, mode(m));
    EXPECT_TRUE(r.rotation_from_orientations);
    EXPECT_LT(r.ate_rot_deg.rmse, 0.5) << toString(m);  // the injected 0.2 deg noise, not 40-150 deg
    EXPECT_LT(r.ate_trans_m.rmse, 0.003) << toString(m);
    EXPECT_NEAR(std::atan2(r.alignment.R(1, 0), r.alignment.R(0, 0)) * 180 / M_PI, -70.0, 0.2);
    EXPECT_TRUE(r.toJson()["alignment"]["rotation_from_orientations"].get<bool>());
  }
}

TEST(TrajectoryEval, MovingTrajectoriesKeepThePositionAlignment) {
  const Traj gt = circle();
  const Sim3 T = makeSim3(rpy(0.3, -0.2, 1.1), Eigen::Vector3d(4, -2, 1), 1.0);
  Traj est = transformed(gt, T);
  for (auto& sp : est) sp.T.q = sp.T.q * Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  const EvalResult r = evaluate(gt, est, mode(AlignMode::SE3));
  EXPECT_FALSE(r.rotation_from_orientations);
  EXPECT_LT(r.ate_trans_m.rmse, 1e-9);                      // positions decide the alignment
  EXPECT_NEAR(r.ate_rot_deg.rmse, 0.2 * 180 / M_PI, 1e-6);  // the orientation bias stays visible
}

TEST(Alignment, SecondaryExtentOfPointLineAndPlane) {
  std::vector<Eigen::Vector3d> line, plane;
  for (int i = 0; i < 20; ++i) {
    line.emplace_back(0.5 * i, 0.25 * i, 0);
    plane.emplace_back(std::cos(0.3 * i), std::sin(0.3 * i), 0);
  }
  EXPECT_LT(secondaryExtent(line), 1e-9);
  EXPECT_GT(secondaryExtent(plane), 0.5);
  EXPECT_EQ(secondaryExtent({}), 0.0);
  EXPECT_THROW(alignFromOrientations({Pose()}, {}, false), InputError);
}

}  // namespace
}  // namespace gf::eval

namespace gf::eval {
namespace {

// Real files read as evo reads them: evo keeps every row and matches each estimate stamp to the
// first ground-truth row of least time difference (numpy argmin), so a duplicated ground-truth
// stamp counts with its first pose and row order does not matter. The lenient reader gives the
// same pairs: evo's figure here, by its definitions, is 0.1 m without alignment, 0 with se3.
TEST(TrajectoryEval, MessyRealFilesGiveEvosResult) {
  const std::string gt_path = ::testing::TempDir() + "gf_messy_gt.tum";
  const std::string est_path = ::testing::TempDir() + "gf_messy_est.tum";
  std::ofstream(gt_path) << "# ground truth\n0 0 0 0 0 0 0 1\n2 2 1 0 0 0 0 1\n1 1 1 0 0 0 0 1\n"
                            "# spliced here\n2 50 -3 0 0 0 0 1\n3 3 0 0 0 0 0 1\n4 4 0 1 0 0 0 1\n";
  std::ofstream(est_path) << "3 3.1 0 0 0 0 0 1\n0 0.1 0 0 0 0 0 1\n1 1.1 1 0 0 0 0 1\n"
                             "2 2.1 1 0 0 0 0 1\n  4\t4.1 0 1 0 0 0 1  \n";
  std::vector<std::string> warnings;
  const auto gt = readTum(gt_path, TumOrder::Lenient, &warnings);
  const auto est = readTum(est_path, TumOrder::Lenient, &warnings);
  EXPECT_EQ(warnings.size(), 3u);  // gt unsorted + duplicate, est unsorted
  EvalOptions o;
  o.align = AlignMode::NONE;
  o.rpe_distances.clear();
  o.rpe_deltas_s.clear();
  const EvalResult none = evaluate(gt, est, o);
  EXPECT_EQ(none.matched, 5u);
  EXPECT_NEAR(none.ate_trans_m.rmse, 0.1, 1e-6);
  o.align = AlignMode::SE3;
  EXPECT_NEAR(evaluate(gt, est, o).ate_trans_m.rmse, 0.0, 1e-6);
  EXPECT_THROW(readTum(gt_path, TumOrder::Strict), InputError);
}

}  // namespace
}  // namespace gf::eval
