// Tightly-coupled GNSS fusion inside the estimator's sliding window (GVINS-style, with
// Ground-Fusion's screening and gating). Owned by gf::Estimator when options.gnss.enable:
//   addEpoch()   buffers each GnssEpoch (and its SPP fix, for the global initialization);
//   addFactors() before each solve: pseudorange + Doppler factors for every screened satellite
//                of every epoch bracketed by two window frames, per-frame clock blocks (one bias
//                per constellation + drift) with bias-drift and drift-smoothness factors, the
//                anchor/yaw blocks with a prior at their previous estimate. Nothing before the
//                global initialization, nothing while the window is slower than lowspeed_mps;
//   afterSolve() after each solve: refreshes the local antenna states of the buffered epochs,
//                runs the global initialization (global_init.hpp) when there is enough motion,
//                degraded/recovered bookkeeping, the anchor per frame time for ENU output.
// Events: gnss_initialized, gnss_epoch (per epoch: used/rejected counts, gating),
// gnss_satellite_rejected (per satellite-epoch with the reason), gnss_lowspeed_start/end,
// gnss_degraded / gnss_recovered, gnss_reinit.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <ceres/problem.h>

#include "estimator/backend/state.hpp"
#include "estimator/factors/marginalization.hpp"
#include "estimator/gnss/ephemeris.hpp"
#include "estimator/gnss_fusion/anchor_filter.hpp"
#include "estimator/gnss_fusion/degraded_monitor.hpp"
#include "estimator/gnss_fusion/global_init.hpp"
#include "estimator/types/event.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

class GnssFusion {
 public:
  /// `lever_i`: antenna position in the IMU frame, m.
  GnssFusion(const GnssFusionOptions& opt, const Eigen::Vector3d& lever_i);
  void setNavigation(std::shared_ptr<const gnss::NavData> nav) { nav_ = std::move(nav); }
  bool hasNavigation() const { return nav_ != nullptr; }
  void setLever(const Eigen::Vector3d& lever_i) { lever_i_ = lever_i; }

  void addEpoch(const GnssEpoch& e);
  void addFactors(ceres::Problem& problem, Window& w);
  void afterSolve(const Window& w);
  std::vector<Event> drainEvents();

  /// Cost functions handed to a MarginalizationInfo (kept alive until marginalize()).
  struct MargTerms {
    std::vector<std::unique_ptr<ceres::CostFunction>> costs;
    std::vector<std::unique_ptr<ceres::LossFunction>> losses;
  };
  /// When window frame 0 is marginalized: the GNSS factors touching it (epochs between frames 0
  /// and 1, clock factors 0-1), frame 0's clock blocks dropped; the anchor, yaw and frame 1's
  /// clocks are kept in the prior.
  void addMarginalization(MarginalizationInfo& info, Window& w, MargTerms& keep);

  /// Whether GNSS factors constrain the local window (its gauge: position, yaw): only with
  /// pose_coupling after the global initialization. The default anchor filter never touches
  /// the window, so the estimator must keep holding its gauge itself. Whether the global
  /// initialization is done (an ENU anchor exists): anchor().has_value().
  bool initialized() const { return initialized_ && opt_.pose_coupling; }
  /// Local poses T_w_x mapped to ENU about origin_ecef (m): only frames that were in the window
  /// after the global initialization, each with the anchor/yaw of its last solve.
  std::vector<std::pair<TimeNs, Pose>> toEnu(const std::vector<std::pair<TimeNs, Pose>>& local,
                                             const Eigen::Vector3d& origin_ecef) const;
  /// Current anchor as ECEF of the local origin (m) and yaw (rad); nullopt before the init.
  std::optional<std::pair<Eigen::Vector3d, double>> anchor() const;

 private:
  struct Buffered {
    GnssEpoch raw;
    bool spp_ok = false;
    Eigen::Vector3d spp_ecef = Eigen::Vector3d::Zero();
    bool has_local = false;
    Eigen::Vector3d p_w = Eigen::Vector3d::Zero(), v_w = Eigen::Vector3d::Zero();  // antenna
    bool screened = false;                 // prepared once, at its first pass in the window
    bool speed_gated = false;              // pose_coupling: gated for low speed at that pass
    gnss_fusion::PreparedEpoch prepared;
    std::map<int, double> clock_seed;      // median pseudorange residual per clock group, m
    bool in_problem = false;               // its factors are in the last solve
    bool filtered = false;                 // processed by the anchor filter path
  };
  struct FrameClock {
    double bias[gnss_fusion::kClockGroups] = {0, 0, 0, 0};  // c * clock bias per group, m
    bool has[gnss_fusion::kClockGroups] = {false, false, false, false};
    double drift = 0;                      // c * clock drift, m/s
  };
  struct AnchorState {
    gnss_fusion::EnuReference ref;
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
    double yaw = 0;
  };
  // gnss_fusion.cpp
  Eigen::Vector3d antennaLocal(const Window& w, std::size_t i, double u, Eigen::Vector3d* v) const;
  Eigen::Vector3d toEcef(const Eigen::Vector3d& p_w) const;
  bool bracket(const Window& w, TimeNs t, std::size_t* i, double* u) const;
  void screenEpoch(Buffered& b, const Window& w, std::size_t i, double u, bool gated);
  FrameClock& clockOf(const Frame& f);
  void addEpochFactors(ceres::Problem& p, Window& w, Buffered& b, std::size_t i, double u);
  void addClockFactors(ceres::Problem& p, Window& w, const std::vector<int>& groups);
  void ensureClocks(const Window& w, const std::vector<int>& groups, const Buffered* seed);
  bool lowSpeed(const Window& w);
  bool epochSlow(const Window& w, std::size_t i, double u) const;
  /// The low-speed gate's test on one horizontal speed (m/s); false with the gate off.
  bool gatedSpeed(double speed_mps) const { return opt_.use_lowspeed_gate && speed_mps < opt_.lowspeed_mps; }
  /// The anchor/yaw and frame-0 priors at their stored values (the solve's and the
  /// marginalization's copies must match).
  ceres::CostFunction* anchorPrior() const;
  ceres::CostFunction* framePrior() const;
  // gnss_fusion_filter.cpp (pose_coupling = false)
  void filterEpochs(const Window& w);
  void filterOne(Buffered& b, const Window& w, std::size_t i, double u);
  bool lowSpeedAt(TimeNs t, double speed_mps);
  void emitEpoch(const Buffered& b, const char* gated, double speed_mps, const gnss_fusion::AnchorUpdate* u);
  void startFilter(const gnss_fusion::GlobalInitResult& r, TimeNs t_last, const Eigen::Vector3d& p_w_last);
  void checkReinit(TimeNs t, int screened, const gnss_fusion::AnchorUpdate& u);
  // gnss_fusion_state.cpp
  void tryGlobalInit(const Window& w);
  void trackDegraded(TimeNs t_newest);
  void emit(TimeNs t, const std::string& type, nlohmann::json detail);
  template <class P>
  void emitTyped(TimeNs t, P payload, nlohmann::json detail = nlohmann::json::object()) {
    events_.push_back(Event::of(t, std::move(payload), std::move(detail)));
  }

  GnssFusionOptions opt_;
  Eigen::Vector3d lever_i_;
  std::shared_ptr<const gnss::NavData> nav_;
  std::deque<Buffered> epochs_;
  std::map<FrameId, FrameClock> clocks_;
  bool initialized_ = false;
  AnchorState cur_;                       // blocks handed to Ceres: cur_.anchor, yaw_block_
  double yaw_block_[1] = {0};
  std::map<TimeNs, AnchorState> anchor_at_;  // per frame time, for ENU output
  FrameClock last_clock_;                 // newest frame's clock, to seed new frames
  TimeNs last_clock_t_ = -1;
  std::vector<int> last_groups_;          // clock groups of the last solve's factors
  bool anchor_prior_added_ = false;       // AnchorYawPrior in the last solve
  Eigen::Vector3d anchor_prior_a_ = Eigen::Vector3d::Zero();
  double anchor_prior_yaw_ = 0;
  Eigen::Vector3d frame_prior_p_ = Eigen::Vector3d::Zero();  // FramePositionYawPrior on frame 0
  double frame_prior_yaw_ = 0;
  std::string last_init_status_;
  bool lowspeed_ = false;
  gnss_fusion::DegradedMonitor degraded_;
  std::vector<Event> events_;
  // anchor filter path
  gnss_fusion::AnchorFilter filter_;
  Eigen::Vector3d last_p_w_ = Eigen::Vector3d::Zero();  // antenna at the last filtered epoch, m
  TimeNs last_update_t_ = -1;             // last epoch that updated the filter
  int gated_run_ = 0;                     // epochs in a row with all satellites gated
};

}  // namespace gf
