// DatasetReader: strictness on hand-made dataset folders (errors name file:line and what was
// expected), stream order with ties, streaming of images.
#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "estimator/io/dataset_format.hpp"
#include "estimator/io/dataset_reader.hpp"
#include "estimator/io/strict_yaml.hpp"

namespace fs = std::filesystem;
using namespace gf;

namespace {

/// A minimal valid dataset: 2 IMU rows, 1 wheel row, 1 RGB-D frame (4x3 px).
class DatasetFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gf_reader_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "rgb");
    fs::create_directories(dir_ / "depth");
    Calibration c;
    c.cam.width = 4;
    c.cam.height = 3;
    saveCalibration((dir_ / "calibration.yaml").string(), c);
    put("imu.csv", "t_ns,wx,wy,wz,ax,ay,az\n10,0.1,0.2,0.3,1,2,9.81\n20,0,0,0,0,0,9.81\n");
    put("wheel.csv", "t_ns,v_mps,omega_radps,ticks_left,ticks_right\n20,0.5,0.1,12,-3\n");
    put("rgbd.csv", "t_ns,rgb,depth,segment\n15,rgb/15.png,depth/15.png,\n");
    cv::imwrite((dir_ / "rgb/15.png").string(), cv::Mat(3, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
    cv::imwrite((dir_ / "depth/15.png").string(), cv::Mat(3, 4, CV_16UC1, cv::Scalar(1500)));
    manifest(2, 1, 1);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void put(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::trunc) << text;
  }
  void manifest(int imu, int wheel, int rgbd, int version = 1) {
    put("dataset.json", "{\"format\":\"groundfusion-dataset\",\"version\":" + std::to_string(version) +
                            ",\"counts\":{\"imu\":" + std::to_string(imu) + ",\"wheel\":" +
                            std::to_string(wheel) + ",\"rgbd\":" + std::to_string(rgbd) + ",\"gnss\":0}}");
  }
  /// Constructs a reader and drains it; returns the InputError text ("" when none).
  std::string errorOf() {
    try {
      DatasetReader r(dir_.string());
      Measurement m;
      while (r.next(m)) {
      }
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_F(DatasetFixture, ValidDatasetStreamsInOrder) {
  DatasetReader r(dir_.string());
  EXPECT_EQ(r.count(), 4u);
  EXPECT_EQ(r.calibration().cam.width, 4);
  Measurement m;
  std::vector<std::pair<TimeNs, std::size_t>> got;
  while (r.next(m)) got.push_back({timeOf(m), m.index()});
  // 10 IMU, 15 RGB-D, 20 IMU before 20 wheel (tie: IMU < wheel < RGB-D < GNSS).
  const std::vector<std::pair<TimeNs, std::size_t>> want{{10, 0}, {15, 2}, {20, 0}, {20, 1}};
  EXPECT_EQ(got, want);
}

TEST_F(DatasetFixture, DecodesValues) {
  DatasetReader r(dir_.string());
  Measurement m;
  ASSERT_TRUE(r.next(m));
  EXPECT_DOUBLE_EQ(std::get<ImuSample>(m).gyro.y(), 0.2);
  ASSERT_TRUE(r.next(m));
  const auto& f = std::get<RgbdFrame>(m);
  EXPECT_EQ(f.depth.at<std::uint16_t>(2, 3), 1500);
  EXPECT_EQ(f.rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3));  // BGR order preserved
  ASSERT_TRUE(r.next(m));
  ASSERT_TRUE(r.next(m));
  EXPECT_EQ(std::get<WheelSample>(m).ticks_right, -3);
}

TEST_F(DatasetFixture, MissingManifestMeansIncomplete) {
  fs::remove(dir_ / "dataset.json");
  const std::string e = errorOf();
  EXPECT_TRUE(contains(e, "dataset.json")) << e;
  EXPECT_TRUE(contains(e, "incomplete")) << e;
}

TEST_F(DatasetFixture, WrongVersionIsRejected) {
  manifest(2, 1, 1, 7);
  EXPECT_TRUE(contains(errorOf(), "\"version\": 1")) << errorOf();
}

TEST_F(DatasetFixture, MalformedImuLineNamesFileAndLine) {
  put("imu.csv", "t_ns,wx,wy,wz,ax,ay,az\n10,0.1,0.2,0.3,1,2,9.81\n20,0,zero,0,0,0,9.81\n");
  const std::string e = errorOf();
  EXPECT_TRUE(contains(e, "imu.csv:3:")) << e;
  EXPECT_TRUE(contains(e, "'wy'")) << e;
  EXPECT_TRUE(contains(e, "expected a number")) << e;
}

TEST_F(DatasetFixture, WrongFieldCountAndHeader) {
  put("wheel.csv", "t_ns,v_mps,omega_radps,ticks_left,ticks_right\n20,0.5,0.1,12\n");
  EXPECT_TRUE(contains(errorOf(), "wheel.csv:2: expected 5 comma-separated fields")) << errorOf();
  put("wheel.csv", "t,v\n20,0.5\n");
  EXPECT_TRUE(contains(errorOf(), "wheel.csv:1: expected the header")) << errorOf();
}

TEST_F(DatasetFixture, NonIntegerTicksAndNonFiniteNumbers) {
  put("wheel.csv", "t_ns,v_mps,omega_radps,ticks_left,ticks_right\n20,0.5,0.1,1.5,0\n");
  EXPECT_TRUE(contains(errorOf(), "'ticks_left': expected an integer")) << errorOf();
  put("wheel.csv", "t_ns,v_mps,omega_radps,ticks_left,ticks_right\n20,nan,0.1,1,0\n");
  EXPECT_TRUE(contains(errorOf(), "expected a finite number")) << errorOf();
}

TEST_F(DatasetFixture, UnsortedTimestamps) {
  put("imu.csv", "t_ns,wx,wy,wz,ax,ay,az\n20,0,0,0,0,0,9.81\n10,0,0,0,0,0,9.81\n");
  EXPECT_TRUE(contains(errorOf(), "imu.csv:3: field 't_ns': expected a time after")) << errorOf();
}

TEST_F(DatasetFixture, CountMismatchWithManifest) {
  manifest(3, 1, 1);
  const std::string e = errorOf();
  EXPECT_TRUE(contains(e, "imu.csv: holds 2 rows but dataset.json counts 3")) << e;
}

TEST_F(DatasetFixture, MissingImageIsNamed) {
  fs::remove(dir_ / "depth/15.png");
  const std::string e = errorOf();
  EXPECT_TRUE(contains(e, "rgbd.csv:2:")) << e;
  EXPECT_TRUE(contains(e, "'depth/15.png'")) << e;
  EXPECT_TRUE(contains(e, "does not exist")) << e;
}

TEST_F(DatasetFixture, ImageNameMustBeItsTimestamp) {
  fs::rename(dir_ / "rgb/15.png", dir_ / "rgb/frame15.png");
  put("rgbd.csv", "t_ns,rgb,depth,segment\n15,rgb/frame15.png,depth/15.png,\n");
  EXPECT_TRUE(contains(errorOf(), "expected image name 'rgb/15.png'")) << errorOf();
  TimeNs t = 0;
  EXPECT_TRUE(dataset::parseImageName("-42.png", t));
  EXPECT_EQ(t, -42);
  EXPECT_FALSE(dataset::parseImageName("12a.png", t));
  EXPECT_FALSE(dataset::parseImageName(".png", t));
  EXPECT_FALSE(dataset::parseImageName("99999999999999999999.png", t));  // int64 overflow
}

TEST_F(DatasetFixture, WrongImageTypeIsRejectedOnRead) {
  cv::imwrite((dir_ / "depth/15.png").string(), cv::Mat(3, 4, CV_8UC1, cv::Scalar(5)));
  const std::string e = errorOf();
  EXPECT_TRUE(contains(e, "depth/15.png")) << e;
  EXPECT_TRUE(contains(e, "expected a 16-bit 1-channel depth")) << e;
  cv::imwrite((dir_ / "depth/15.png").string(), cv::Mat(3, 4, CV_16UC1, cv::Scalar(5)));
  cv::imwrite((dir_ / "rgb/15.png").string(), cv::Mat(6, 4, CV_8UC3, cv::Scalar(5)));
  EXPECT_TRUE(contains(errorOf(), "expected 4x3 px")) << errorOf();
}

TEST_F(DatasetFixture, CorruptImageIsRejected) {
  put("rgb/15.png", "not a png");
  EXPECT_TRUE(contains(errorOf(), "cannot decode")) << errorOf();
}

TEST_F(DatasetFixture, MalformedFaultsLine) {
  put("faults.jsonl", "{\"type\":\"slip\",\"start\":1,\"end\":2}\n{\"type\":\"slip\",\"start\":\"x\"}\n");
  EXPECT_TRUE(contains(errorOf(), "faults.jsonl:2:")) << errorOf();
}

TEST(DatasetFormat, FormatDoubleRoundTripsAndRejectsNan) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-308, 6.02214076e23, 5e-324}) {
    const std::string s = dataset::formatDouble(v);
    double back = 0;  // std::from_chars, as the reader parses (std::stod rejects subnormals)
    const auto r = std::from_chars(s.data(), s.data() + s.size(), back);
    EXPECT_EQ(r.ec, std::errc()) << s;
    EXPECT_EQ(back, v) << s;
  }
  EXPECT_THROW(dataset::formatDouble(std::nan("")), std::invalid_argument);
}
