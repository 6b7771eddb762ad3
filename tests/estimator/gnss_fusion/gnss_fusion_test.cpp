// GnssFusion end to end on synthetic epochs (window-coupled mode): global initialization on a
// straight drive, then the low-speed gate per epoch and the window's position/yaw prior.
#include "estimator/gnss_fusion/gnss_fusion.hpp"

#include <cmath>
#include <memory>
#include <string>

#include <ceres/problem.h>
#include <gtest/gtest.h>

#include "tests/estimator/gnss_fusion/synthetic_gnss.hpp"

namespace gf::gnss_fusion::test {
namespace {

constexpr std::size_t kWindow = 4;
constexpr double kFrameDtS = 0.5;

class GnssFusionWindowMode : public ElkoDriveTest {
 protected:
  void SetUp() override {
    ElkoDriveTest::SetUp();
    if (IsSkipped()) return;
    opt_.enable = true;
    opt_.pose_coupling = true;
  }
  /// One window frame at time t (s) on the drive, with local velocity v (m/s); position p_w.
  void pushFrame(double t, const Eigen::Vector3d& p_w, const Eigen::Vector3d& v) {
    auto f = std::make_unique<Frame>();
    f->id = next_id_++;
    f->t_ns = static_cast<TimeNs>(t * 1e9);
    f->setPose(Pose(Eigen::Quaterniond::Identity(), p_w));
    f->v() = v;
    w_.push(std::move(f));
    if (w_.size() > kWindow) w_.take(0);
  }
  /// An epoch at time t (s) measured at local position p_w with local velocity v.
  void addEpoch(double t, const Eigen::Vector3d& p_w, const Eigen::Vector3d& v) {
    RxTruth rx;
    rx.pos_ecef = drive_.ecef(p_w);
    rx.vel_ecef = drive_.ref.R_ecef_enu * rotZ(drive_.yaw, v);
    fusion_->addEpoch(makeEpoch(nav_, t0_ + t, static_cast<TimeNs>(t * 1e9), rx));
  }
  /// One "solve": factors into a fresh problem, then the after-solve bookkeeping; the events.
  std::vector<Event> step() {
    ceres::Problem p;
    fusion_->addFactors(p, w_);
    residuals_ = p.NumResidualBlocks();
    fusion_->afterSolve(w_);
    return fusion_->drainEvents();
  }
  /// Drives at vel_w for `seconds` from t (frames every 0.5 s, an epoch every second); returns
  /// whether gnss_initialized was emitted.
  bool drive(double& t, Eigen::Vector3d& p, double seconds) {
    bool init = false;
    for (double end = t + seconds; t < end - 1e-9;) {
      t += kFrameDtS;
      p += drive_.vel_w * kFrameDtS;
      pushFrame(t, p, drive_.vel_w);
      if (std::fmod(t, 1.0) < 1e-9) addEpoch(t, p, drive_.vel_w);
      for (const Event& e : step()) init = init || e.type == "gnss_initialized";
    }
    return init;
  }
  /// A fresh fusion with opt_ and an empty window, driven 14 s: whether it initialized.
  bool startInitialized(double& t, Eigen::Vector3d& p) {
    fusion_ = std::make_unique<GnssFusion>(opt_, Eigen::Vector3d::Zero());
    fusion_->setNavigation(std::make_shared<const gnss::NavData>(nav_));
    w_.clear();
    return drive(t, p, 14.0);
  }
  static std::string gatedAt(const std::vector<Event>& ev, double t) {
    for (const Event& e : ev)
      if (e.as<ev::GnssEpoch>() && std::abs(toSec(e.t_ns) - t) < 1e-6) return e.as<ev::GnssEpoch>()->gated;
    return "";
  }

  struct SlowRun {
    std::string gated;        // gnss_epoch.gated of the slow epoch
    bool window_slow = false;  // gnss_lowspeed_start emitted
    int residuals = 0;         // residual blocks of that solve
  };
  /// A 17 s drive at 1 m/s (the global initialization runs on it), then two slow frames
  /// (0.05 m/s) after the fast ones: window mean (2 x 1.02 + 2 x 0.05) / 4 = 0.54 m/s is above
  /// 0.3 m/s, but an epoch between the two slow frames is not.
  SlowRun slowRun(bool gate) {
    opt_.use_lowspeed_gate = gate;
    double t = 0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    EXPECT_TRUE(startInitialized(t, p)) << "no global initialization on a 14 m drive";
    drive(t, p, 3.0);
    EXPECT_GT(residuals_, 0) << "fast window: GNSS factors expected";
    const Eigen::Vector3d slow = 0.05 * drive_.vel_w.normalized();
    t += kFrameDtS;
    p += slow * kFrameDtS;
    pushFrame(t, p, slow);
    step();
    t += kFrameDtS;
    p += slow * kFrameDtS;
    const double t_slow = t - 0.25;
    addEpoch(t_slow, p - slow * 0.25, slow);
    pushFrame(t, p, slow);
    const std::vector<Event> ev = step();
    SlowRun r;
    r.gated = gatedAt(ev, t_slow);
    r.residuals = residuals_;
    for (const Event& e : ev) r.window_slow = r.window_slow || e.type == "gnss_lowspeed_start";
    return r;
  }

  GnssFusionOptions opt_;
  std::unique_ptr<GnssFusion> fusion_;
  Window w_;
  FrameId next_id_ = 1;
  int residuals_ = 0;
};

TEST_F(GnssFusionWindowMode, AnEpochBetweenSlowFramesIsGatedWhileTheWindowMeanIsFast) {
  const SlowRun on = slowRun(true);
  EXPECT_EQ(on.gated, "lowspeed");
  EXPECT_FALSE(on.window_slow) << "the window mean is fast: no gnss_lowspeed_start";
  const SlowRun off = slowRun(false);
  EXPECT_EQ(off.gated, "none");
  // The window also holds the last fast epoch: its factors stay, the slow epoch's are added
  // only without the gate.
  EXPECT_GT(on.residuals, 0);
  EXPECT_GT(off.residuals, on.residuals);
}

TEST_F(GnssFusionWindowMode, WindowFactorsStartWithAPositionYawPriorOnFrameZero) {
  for (const bool on : {true, false}) {
    opt_.window_gauge_prior = on;
    double t = 0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    ASSERT_TRUE(startInitialized(t, p));
    ceres::Problem problem;  // no marginalization prior holds the anchor: the priors are added
    fusion_->addFactors(problem, w_);
    std::vector<ceres::ResidualBlockId> blocks;
    if (problem.HasParameterBlock(w_[0].pose)) problem.GetResidualBlocksForParameterBlock(w_[0].pose, &blocks);
    int priors = 0;
    for (ceres::ResidualBlockId id : blocks) {
      std::vector<double*> params;
      problem.GetParameterBlocksForResidualBlock(id, &params);
      priors += params.size() == 1 && problem.GetCostFunctionForResidualBlock(id)->num_residuals() == 4;
    }
    EXPECT_EQ(priors, on ? 1 : 0) << "window_gauge_prior " << on;
  }
}

}  // namespace
}  // namespace gf::gnss_fusion::test
