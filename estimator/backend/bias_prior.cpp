#include "estimator/backend/bias_prior.hpp"

#include <ceres/autodiff_cost_function.h>

namespace gf {
namespace {

struct AccBiasPrior {
  explicit AccBiasPrior(double sigma) : inv_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* sb, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = sb[3 + k] * T(inv_);
    return true;
  }
  double inv_;  // 1 / (m/s^2)
};

}  // namespace

ceres::CostFunction* newAccBiasPriorCost(double sigma_mps2) {
  return new ceres::AutoDiffCostFunction<AccBiasPrior, 3, kSpeedBiasSize>(new AccBiasPrior(sigma_mps2));
}

std::shared_ptr<MarginalizationInfo> accBiasPrior(Frame& f, double sigma_mps2) {
  auto info = std::make_shared<MarginalizationInfo>();
  std::unique_ptr<ceres::CostFunction> cost(newAccBiasPriorCost(sigma_mps2));
  info->addResidualBlock(cost.get(), nullptr, {f.sb}, {});
  info->marginalize();
  return info;
}

}  // namespace gf
