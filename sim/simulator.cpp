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

void Simulator::enableSegmentation(bool on) { impl_->segmentation = on; }

bool Simulator::takeSegment(TimeNs t_ns, cv::Mat& mask) {
  const auto it = impl_->segments.find(t_ns);
  if (it == impl_->segments.end()) return false;
  mask = it->second;
  impl_->segments.erase(it);
  return true;
}

const std::vector<WheelTruthSample>& Simulator::wheelTruth() const {
  return impl_->wheel_truth;
}

double Simulator::time() const { return toSec(std::max<TimeNs>(impl_->released_ns, 0)); }

}  // namespace gf::sim
