// Internals of the SPP shared by spp.cpp and spp_velocity.cpp: per-satellite measurement model
// at a receiver position.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "estimator/gnss/sat_position.hpp"
#include "estimator/gnss/spp.hpp"

namespace gf::gnss::detail {

/// One satellite with its transmit-time state.
struct SppCandidate {
  const GnssObservation* obs = nullptr;
  TransmitSat tx;
  int clock_group = 0;  // index into the clock systems (GPS/QZSS share 0)
};

/// Model of one pseudorange at a receiver position (ECEF, m).
struct SppRow {
  bool usable = false;   // above the mask (or no position yet)
  Eigen::Vector3d los = Eigen::Vector3d::Zero();  // unit vector receiver -> satellite (reception ECEF)
  Eigen::Vector3d sat_pos = Eigen::Vector3d::Zero(), sat_vel = Eigen::Vector3d::Zero();
  double range_m = 0.0;  // geometric range incl. Earth rotation, m
  double predicted_m = 0.0;  // range - c*dts + iono + tropo (no receiver clock), m
  double var_m2 = 0.0;
  AzEl azel;
  double iono_m = 0.0, tropo_m = 0.0;
};

SppRow modelPseudorange(const SppCandidate& c, const Eigen::Vector3d& rx, const NavData& nav,
                        const SppOptions& opt);

/// Doppler velocity + drift for the used candidates; fills result.vel_*, sats' Doppler residuals.
void solveVelocity(const std::vector<SppCandidate>& cands, const std::vector<bool>& used,
                   const NavData& nav, const SppOptions& opt, SppResult& res);

}  // namespace gf::gnss::detail
