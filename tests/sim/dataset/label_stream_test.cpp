// labels.csv streamed (sim/dataset/label_stream.hpp) against the whole-history writer
// (writeLabels): same bytes for the same input, whatever the chunking and the noting delay.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/dataset/label_stream.hpp"

namespace gf::sim {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Input {
  std::vector<TruthSample> truth;        // 1 kHz
  std::vector<WheelTruthSample> wheels;  // 100 Hz
  LabelTimes times;                      // wheel 25 Hz, rgbd 15 Hz
  std::vector<FaultEvent> faults;
};

// Random stops and slips over `seconds`, seeded.
Input makeInput(double seconds, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Input in;
  bool moving = true, slipping = false;
  for (TimeNs t = 0; t <= toNs(seconds); t += 1'000'000) {
    if (t % 200'000'000 == 0) moving = u(rng) < 0.6, slipping = u(rng) < 0.2;
    TruthSample s;
    s.t_ns = t;
    s.v_w = Eigen::Vector3d(moving ? 0.5 : 0.0, 0, 0);
    in.truth.push_back(s);
    if (t % 10'000'000 == 0) {
      WheelTruthSample w;
      w.t_ns = t;
      w.contact[0] = w.contact[1] = true;
      w.rim_mps[0] = w.rim_mps[1] = slipping ? 0.3 : 0.0;
      in.wheels.push_back(w);
    }
    if (t % 40'000'000 == 0) in.times.wheel.push_back(t);
    if (t % 66'000'000 == 3'000'000) in.times.rgbd.push_back(t);
  }
  in.faults.push_back({"carpet_pull", 1.0, 2.5});
  in.faults.push_back({"occlusion", 0.5, 1.2});
  return in;
}

// Feeds the stream as the runner does: stamps noted `lag_ms` after the truth reached them,
// truth in chunks of `chunk` samples.
void feed(LabelStream& ls, const Input& in, std::size_t chunk, TimeNs lag_ns) {
  std::size_t iw = 0, ir = 0, jw = 0;
  for (std::size_t i = 0; i < in.truth.size(); i += chunk) {
    const std::size_t end = std::min(in.truth.size(), i + chunk);
    ls.addTruth({in.truth.begin() + static_cast<long>(i), in.truth.begin() + static_cast<long>(end)});
    const TimeNs now = in.truth[end - 1].t_ns;
    std::vector<WheelTruthSample> w;
    for (; jw < in.wheels.size() && in.wheels[jw].t_ns <= now; ++jw) w.push_back(in.wheels[jw]);
    ls.addWheelTruth(w);
    for (; iw < in.times.wheel.size() && in.times.wheel[iw] + lag_ns <= now; ++iw) ls.note(in.times.wheel[iw], 0);
    for (; ir < in.times.rgbd.size() && in.times.rgbd[ir] + lag_ns <= now; ++ir) ls.note(in.times.rgbd[ir], 1);
  }
  for (; iw < in.times.wheel.size(); ++iw) ls.note(in.times.wheel[iw], 0);
  for (; ir < in.times.rgbd.size(); ++ir) ls.note(in.times.rgbd[ir], 1);
}

TEST(LabelStream, SameBytesAsTheWholeHistoryWriter) {
  const Input in = makeInput(6.0, 3);
  const std::string dir = ::testing::TempDir();
  writeLabels(dir + "/labels_full.csv", in.times, in.truth, in.faults, in.wheels);
  const std::string want = slurp(dir + "/labels_full.csv");
  ASSERT_GT(want.size(), 1000u);
  for (const auto& [chunk, lag_ms] : std::vector<std::pair<std::size_t, int>>{{1, 0}, {7, 30}, {250, 500}}) {
    LabelStream ls;
    feed(ls, in, chunk, lag_ms * 1'000'000LL);
    ls.write(dir + "/labels_stream.csv", in.faults);
    EXPECT_EQ(slurp(dir + "/labels_stream.csv"), want) << "chunk " << chunk << " lag " << lag_ms << " ms";
  }
}

TEST(LabelStream, KeepsOnlyAShortBufferAndRefusesStampsNotedTooLate) {
  const Input in = makeInput(6.0, 5);
  LabelStream ls;
  ls.addTruth(in.truth);  // all 6 s at once: only buffer_s stays
  ls.addWheelTruth(in.wheels);
  EXPECT_NO_THROW(ls.note(toNs(5.0), 1));
  EXPECT_THROW(ls.note(toNs(1.0), 1), std::logic_error);
  EXPECT_EQ(ls.rows(), 1u);
}

TEST(LabelStream, StampsBeyondTheTruthAreResolvedAtTheEnd) {
  Input in = makeInput(1.0, 7);
  LabelStream ls;
  ls.addTruth(in.truth);
  ls.addWheelTruth(in.wheels);
  ls.note(toNs(1.5), 1);  // after the last sample: the last sample decides
  const std::string dir = ::testing::TempDir();
  ls.write(dir + "/labels_end.csv", {});
  const bool still = in.truth.back().v_w.norm() < 0.01;
  EXPECT_EQ(slurp(dir + "/labels_end.csv"),
            std::string(labelsHeader()) + "1500000000,rgbd," + (still ? "1" : "0") + ",0,0\n");
}

}  // namespace
}  // namespace gf::sim
