// Summary statistics of an error sequence, as evo reports them (numpy definitions: population
// std, median averaging the two middle values for an even count).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace gf::eval {

struct ErrorStats {
  std::size_t count = 0;  // number of errors; all values below are NaN when 0
  double rmse = 0.0, mean = 0.0, median = 0.0, std = 0.0, min = 0.0, max = 0.0;

  /// {"count":..,"rmse":..,...}; values are null when count == 0 (never a silent 0).
  nlohmann::json toJson() const;
};

ErrorStats computeStats(std::vector<double> errors);

/// Rotation angle of a rotation, deg, in [0, 180].
double rotationAngleDeg(const Eigen::Quaterniond& q);

}  // namespace gf::eval
