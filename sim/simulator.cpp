#include "sim/simulator.hpp"

#include <algorithm>

#include "sim/simulator_impl.hpp"

namespace gf::sim {

Simulator::Simulator(const SimConfig& cfg) : impl_(std::make_unique<Impl>(cfg)) {}

Simulator::~Simulator() = default;

bool Simulator::next(std::vector<Measurement>& out) { return impl_->next(out); }

const Calibration& Simulator::calibration() const { return impl_->calib; }

const std::vector<TruthSample>& Simulator::truth() const { return impl_->truth; }

const std::vector<FaultEvent>& Simulator::faultTimeline() const {
  return impl_->faults->timeline();
}

const std::vector<WheelTruthSample>& Simulator::wheelTruth() const {
  return impl_->wheel_truth;
}

double Simulator::time() const { return toSec(std::max<TimeNs>(impl_->released_ns, 0)); }

}  // namespace gf::sim
