// GNSS global initialization (GVINS-style, three steps) from epochs that already have a local
// estimate (antenna position and velocity in the estimator's world frame w):
//   1. coarse anchor: the mean of the epochs' SPP fixes becomes the ENU reference point;
//   2. yaw of w in ENU and the clock drift per epoch from Dopplers: the range rate is linear in
//      (cos yaw, sin yaw, drift_k), solved by least squares, yaw = atan2;
//   3. anchor refinement: Gauss-Newton on all pseudoranges for the anchor (origin of w in ENU)
//      and a clock bias per constellation per epoch, with the yaw of step 2.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimator/gnss_fusion/gnss_factors.hpp"
#include "estimator/gnss_fusion/sat_screening.hpp"

namespace gf::gnss_fusion {

struct InitSample {
  PreparedEpoch epoch;                      // screened satellites (usable ones are used)
  Eigen::Vector3d spp_ecef = Eigen::Vector3d::Zero();  // SPP fix of this epoch, m
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();       // local antenna position, m
  Eigen::Vector3d v_w = Eigen::Vector3d::Zero();       // local antenna velocity, m/s
};

struct GlobalInitResult {
  bool ok = false;
  std::string status;                       // "ok" or why not
  EnuReference ref;                         // step 1
  double yaw_rad = 0;                       // step 2: p_enu = Rz(yaw) p_w + anchor
  double yaw_scale = 0;                     // |(cos, sin)| of the linear solve (1 ideally)
  std::vector<double> drift_mps;            // step 2, per sample
  Eigen::Vector3d anchor_enu = Eigen::Vector3d::Zero();  // step 3, m
  std::vector<std::map<int, double>> clock_m;  // step 3, per sample, per clock group
  double pr_rms_m = 0;                      // weighted pseudorange residual RMS after step 3
  double dopp_rms_mps = 0;                  // range-rate residual RMS after step 2
};

EnuReference enuReferenceAt(const Eigen::Vector3d& ref_ecef);

GlobalInitResult globalInit(const std::vector<InitSample>& samples);

/// Step 2 alone (exposed for tests).
bool yawFromDoppler(const std::vector<InitSample>& samples, const EnuReference& ref,
                    GlobalInitResult& out);
/// Step 3 alone.
bool refineAnchor(const std::vector<InitSample>& samples, GlobalInitResult& out);

}  // namespace gf::gnss_fusion
