// Long runs keep compact data (issue #13 soak): TruthStream keeps the truth samples the
// evaluation needs and gives the same association and stillness as the full-rate truth;
// EventLog writes every event and keeps only the graded ones; both publish atomically.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "estimator/io/tum.hpp"
#include "scenarios/eval/association.hpp"
#include "scenarios/run/detection.hpp"
#include "scenarios/run/event_log.hpp"
#include "scenarios/run/truth_stream.hpp"

namespace gf {
namespace {
namespace fs = std::filesystem;

// 1 kHz body truth over 6 s: a curve, standing still in [2, 3.5) s.
std::vector<StampedPose> fullTruth() {
  std::vector<StampedPose> gt;
  double x = 0, yaw = 0;
  for (TimeNs t = 0; t <= 6'000'000'000; t += 1'000'000) {
    const double s = toSec(t);
    const bool still = s >= 2.0 && s < 3.5;
    x += still ? 0.0 : 0.0005;
    yaw += still ? 0.0 : 0.0002;
    StampedPose p;
    p.t = s;
    p.T.p = Eigen::Vector3d(x, 0.1 * std::sin(yaw), 0);
    p.T.q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    gt.push_back(p);
  }
  return gt;
}

std::vector<StampedPose> stampsAt(double rate_hz, double t_end) {
  std::vector<StampedPose> out;
  for (int k = 1; k / rate_hz < t_end; ++k) {
    StampedPose p;
    p.t = toSec(TimeNs(std::llround(k * 1e9 / rate_hz)) + 333);  // off the physics grid
    out.push_back(p);
  }
  return out;
}

TEST(TruthStream, CompactTruthAssociatesExactlyLikeTheFullTruth) {
  const auto gt = fullTruth();
  const auto frames = stampsAt(15.0, 6.0), wheel = stampsAt(25.0, 6.0);
  std::vector<double> stamps;  // the stream's order: frames and wheel samples merged
  for (const auto* v : {&frames, &wheel})
    for (const auto& p : *v) stamps.push_back(p.t);
  std::sort(stamps.begin(), stamps.end());
  const std::string path = ::testing::TempDir() + "/truth_stream_gt.tum";
  fs::remove(path);
  TruthStream ts({path});
  std::size_t i = 0, k = 0;
  bool ahead = false;  // alternately note stamps before and after their truth arrived
  for (std::size_t chunk = 1; i < gt.size(); chunk = chunk % 37 + 5) {  // uneven chunks
    std::vector<StampedPose> part(gt.begin() + i, gt.begin() + std::min(gt.size(), i + chunk));
    i += part.size();
    ts.add(part);
    const double upto = part.back().t + (ahead ? 0.03 : -0.01);
    while (k < stamps.size() && stamps[k] < upto) ts.noteTime(stamps[k++]);
    ahead = !ahead;
  }
  EXPECT_FALSE(fs::exists(path));  // not published before commit
  ts.commit();
  const auto& compact = ts.compact();
  EXPECT_EQ(ts.samples(), gt.size());
  EXPECT_LT(compact.size(), gt.size() / 8);
  EXPECT_EQ(readTum(path).size(), gt.size());  // the file holds every sample
  for (const auto* est : {&frames, &wheel}) {
    const auto a = eval::associate(gt, *est, 0.01), b = eval::associate(compact, *est, 0.01);
    ASSERT_EQ(a.gt.size(), b.gt.size());
    ASSERT_EQ(a.gt.size(), est->size());
    for (std::size_t k = 0; k < a.gt.size(); ++k) {
      EXPECT_EQ(a.gt[k].T.p, b.gt[k].T.p) << k;
      EXPECT_EQ(a.gt[k].T.q.coeffs(), b.gt[k].T.q.coeffs()) << k;
    }
  }
  const auto still = ts.stillWindows();
  EXPECT_EQ(still, truthWindows("stationary", {}, gt));
  ASSERT_EQ(still.size(), 1u);
  EXPECT_NEAR(still[0].first, 2.0, 0.002);
  EXPECT_NEAR(still[0].second, 3.5, 0.002);
}

TEST(TruthStream, NonStreamingSourceKeepsEverything) {
  const auto gt = fullTruth();
  TruthStream ts({});
  for (const auto& f : stampsAt(15.0, 6.0)) ts.noteTime(f.t);
  ts.add(gt);  // all at the end, as a dataset source hands it over
  ts.commit();
  EXPECT_GE(ts.compact().size(), 180u);
  const auto a = eval::associate(gt, stampsAt(15.0, 6.0), 0.01);
  const auto b = eval::associate(ts.compact(), stampsAt(15.0, 6.0), 0.01);
  ASSERT_EQ(a.gt.size(), b.gt.size());
  for (std::size_t k = 0; k < a.gt.size(); ++k) EXPECT_EQ(a.gt[k].T.p, b.gt[k].T.p);
}

TEST(EventLog, WritesEveryEventKeepsTheGradedOnes) {
  const std::string path = ::testing::TempDir() + "/event_log.jsonl";
  fs::remove(path);
  {
    EventLog interrupted(path, {});
    interrupted.add({1, "keyframe", {{"is_keyframe", true}}});
  }
  EXPECT_FALSE(fs::exists(path));  // destroyed without commit: nothing published
  EventLog log(path, {"keyframe"});
  for (int i = 0; i < 100; ++i) {
    log.add(Event::of(TimeNs(i) * 66'000'000, ev::Solver{2, 1.0 * i, 1.0, 2.0, i}));
    log.add({TimeNs(i) * 66'000'000, "keyframe", {{"is_keyframe", i % 2 == 0}}});
    log.add({TimeNs(i) * 66'000'000, "features", {{"tracked", i}}});
  }
  log.add(Event::of(7'000'000'000, ev::Initialized{"visual", 0.9}));
  log.add({8'000'000'000, "wheel_anomaly", {{"diff_m", 0.03}}});
  log.commit();
  EXPECT_EQ(log.count(), 302u);
  ASSERT_EQ(log.kept().size(), 102u);  // keyframe (graded) + initialized + wheel_anomaly
  EXPECT_EQ(log.kept()[0].type, "keyframe");
  EXPECT_EQ(log.kept()[100].as<ev::Initialized>()->mode, "visual");
  std::ifstream in(path);
  std::size_t lines = 0;
  for (std::string l; std::getline(in, l);) {
    EXPECT_EQ(nlohmann::json::parse(l).count("type"), 1u);
    ++lines;
  }
  EXPECT_EQ(lines, 302u);
}

}  // namespace
}  // namespace gf
