// Estimator variants used as baselines (ablations run on the same measurements): each is the
// full estimator with a few options overridden, e.g. "vio_no_wheel" = use_wheel=false.
#pragma once

#include <string>
#include <vector>

namespace gf {

/// True when `name` is an estimator variant (not a stand-alone baseline).
bool isEstimatorVariant(const std::string& name);
/// The overrides ("key=value") that define the variant; throws InputError for unknown names.
std::vector<std::string> variantOverrides(const std::string& name);
/// All variant names.
std::vector<std::string> variantNames();

}  // namespace gf
