// Round trip: synthetic measurements (random numbers and random images) written by the
// DatasetWriter read back by the DatasetReader as bit-identical structs in identical order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "estimator/io/dataset_format.hpp"
#include "estimator/io/dataset_reader.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "estimator/io/tum.hpp"
#include "sim/dataset/dataset_writer.hpp"

namespace fs = std::filesystem;
using namespace gf;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gf_writer_test_" + name);
  fs::remove_all(d);
  return d;
}

Calibration smallCalib() {
  Calibration c;
  c.cam.width = 16;
  c.cam.height = 12;
  c.cam.fx = c.cam.fy = 20;
  c.cam.cx = 7.5;
  c.cam.cy = 5.5;
  return c;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0;
}

/// Random-content stream: IMU at 200 Hz, wheel at 25 Hz, RGB-D at 15 Hz, with shared stamps.
std::vector<Measurement> makeStream(std::mt19937_64& rng, const Calibration& c) {
  std::normal_distribution<double> n(0.0, 3.0);
  std::uniform_int_distribution<int> pix(0, 65535);
  std::vector<Measurement> out;
  for (int k = 0; k < 200; ++k) {  // 1 s
    const TimeNs t = 1000000000LL + k * 5000000LL;
    out.push_back(ImuSample{t, {n(rng), n(rng), n(rng)}, {n(rng), n(rng) * 1e-300, n(rng) * 1e10}});
    if (k % 8 == 0) out.push_back(WheelSample{t, n(rng), n(rng), pix(rng) - 30000, k * 1000003LL});
    if (k % 13 == 0) {
      RgbdFrame f;
      f.t_ns = t;
      f.rgb.create(c.cam.height, c.cam.width, CV_8UC3);
      f.depth.create(c.cam.height, c.cam.width, CV_16UC1);
      cv::randu(f.rgb, 0, 256);
      for (int i = 0; i < f.depth.rows * f.depth.cols; ++i) f.depth.at<std::uint16_t>(i) = pix(rng);
      out.push_back(f);
    }
  }
  return out;
}

void expectSame(const Measurement& a, const Measurement& b) {
  ASSERT_EQ(a.index(), b.index());
  ASSERT_EQ(timeOf(a), timeOf(b));
  if (const auto* x = std::get_if<ImuSample>(&a)) {
    const auto& y = std::get<ImuSample>(b);
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(sameBits(x->gyro[i], y.gyro[i])) << x->gyro[i] << " vs " << y.gyro[i];
      EXPECT_TRUE(sameBits(x->acc[i], y.acc[i])) << x->acc[i] << " vs " << y.acc[i];
    }
  } else if (const auto* w = std::get_if<WheelSample>(&a)) {
    const auto& z = std::get<WheelSample>(b);
    EXPECT_TRUE(sameBits(w->v_mps, z.v_mps));
    EXPECT_TRUE(sameBits(w->omega_radps, z.omega_radps));
    EXPECT_EQ(w->ticks_left, z.ticks_left);
    EXPECT_EQ(w->ticks_right, z.ticks_right);
  } else {
    const auto& f = std::get<RgbdFrame>(a);
    const auto& g = std::get<RgbdFrame>(b);
    EXPECT_TRUE(sameMat(f.rgb, g.rgb));
    EXPECT_TRUE(sameMat(f.depth, g.depth));
  }
}

}  // namespace

TEST(DatasetWriter, RoundTripIsBitIdenticalInStreamOrder) {
  const fs::path dir = freshDir("roundtrip");
  const Calibration calib = smallCalib();
  std::mt19937_64 rng(42);
  std::vector<Measurement> stream = makeStream(rng, calib);
  {
    sim::DatasetWriter w(dir.string(), calib);
    // Write in a scrambled order: the reader must restore the canonical stream order.
    std::vector<Measurement> shuffled = stream;
    std::stable_sort(shuffled.begin(), shuffled.end(),
                     [](const Measurement& a, const Measurement& b) { return a.index() > b.index(); });
    for (const auto& m : shuffled) w.write(m);
    w.finish();
  }
  std::stable_sort(stream.begin(), stream.end(), dataset::measurementBefore);
  DatasetReader r(dir.string());
  ASSERT_EQ(r.count(), stream.size());
  EXPECT_NEAR(r.calibration().cam.fx, calib.cam.fx, 0.0);
  Measurement m;
  for (const auto& want : stream) {
    ASSERT_TRUE(r.next(m));
    expectSame(want, m);
  }
  EXPECT_FALSE(r.next(m));
}

TEST(DatasetWriter, TiesAreImuWheelRgbd) {
  const fs::path dir = freshDir("ties");
  const Calibration calib = smallCalib();
  {
    sim::DatasetWriter w(dir.string(), calib);
    RgbdFrame f{5, cv::Mat(12, 16, CV_8UC3, cv::Scalar(1, 2, 3)), cv::Mat(12, 16, CV_16UC1, cv::Scalar(7))};
    w.write(f);
    w.write(WheelSample{5, 1.0, 0.0, 0, 0});
    w.write(ImuSample{5});
    w.write(ImuSample{6});
    w.finish();
  }
  DatasetReader r(dir.string());
  Measurement m;
  std::vector<std::size_t> kinds;
  while (r.next(m)) kinds.push_back(m.index());
  EXPECT_EQ(kinds, (std::vector<std::size_t>{0, 1, 2, 0}));
}

TEST(DatasetWriter, ManifestTruthFaultsAndSegment) {
  const fs::path dir = freshDir("extras");
  const Calibration calib = smallCalib();
  {
    sim::DatasetWriter w(dir.string(), calib);
    w.write(ImuSample{100});
    RgbdFrame f{2000000100LL, cv::Mat(12, 16, CV_8UC3, cv::Scalar(9, 8, 7)), cv::Mat(12, 16, CV_16UC1, cv::Scalar(1234))};
    w.write(f, cv::Mat(12, 16, CV_16UC1, cv::Scalar(42)));
    sim::TruthSample t0, t1;
    t0.t_ns = 100;
    t1.t_ns = 2000000100LL;
    t1.T_w_b = Pose(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())), {1.25, -2, 0.1});
    w.writeTruth({t0, t1});
    w.writeFaults({{"wheel_slip", 1.5, 2.5}, {"darkness", 3, 4.25}});
    EXPECT_FALSE(fs::exists(dir / "dataset.json"));  // manifest only at finish()
    w.finish();
    EXPECT_THROW(w.write(ImuSample{200}), std::logic_error);
  }
  DatasetReader r(dir.string());
  EXPECT_EQ(r.manifest()["counts"]["truth"].get<int>(), 2);
  EXPECT_NEAR(r.manifest()["duration_s"].get<double>(), 2.0, 1e-12);
  ASSERT_EQ(r.faults().size(), 2u);
  EXPECT_EQ(r.faults()[1].type, "darkness");
  EXPECT_DOUBLE_EQ(r.faults()[1].end_s, 4.25);
  const auto truth = readTum(r.groundTruthPath());
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_NEAR(truth[1].T.p.x(), 1.25, 1e-12);
  EXPECT_NEAR(gf::yawOf(truth[1].T.q), 0.3, 1e-12);
  const cv::Mat seg = cv::imread(r.segmentPath(2000000100LL), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(seg.type(), CV_16UC1);
  EXPECT_EQ(seg.at<std::uint16_t>(3, 4), 42);
  EXPECT_EQ(r.segmentPath(100), "");
}

TEST(DatasetWriter, UnfinishedDatasetIsRejected) {
  const fs::path dir = freshDir("unfinished");
  {
    sim::DatasetWriter w(dir.string(), smallCalib());
    w.write(ImuSample{1});
  }  // destroyed without finish()
  try {
    DatasetReader r(dir.string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("incomplete"), std::string::npos) << e.what();
  }
}

TEST(DatasetWriter, RejectsBadInput) {
  const fs::path dir = freshDir("bad");
  sim::DatasetWriter w(dir.string(), smallCalib());
  w.write(ImuSample{10});
  EXPECT_THROW(w.write(ImuSample{10}), std::invalid_argument);   // not increasing
  EXPECT_THROW(w.write(ImuSample{20, Eigen::Vector3d(std::nan(""), 0, 0)}), std::invalid_argument);
  RgbdFrame gray{30, cv::Mat(12, 16, CV_8UC1), cv::Mat(12, 16, CV_16UC1)};
  EXPECT_THROW(w.write(gray), std::invalid_argument);
  RgbdFrame small{30, cv::Mat(6, 8, CV_8UC3), cv::Mat(6, 8, CV_16UC1)};
  EXPECT_THROW(w.write(small), std::invalid_argument);
  EXPECT_THROW(sim::DatasetWriter(dir.string(), smallCalib()), std::runtime_error);  // not empty
}
