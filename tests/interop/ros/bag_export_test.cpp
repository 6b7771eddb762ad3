// Export of a dataset to a bag and import back: the same measurement stream, bit for bit.
#include <filesystem>
#include <variant>

#include <gtest/gtest.h>
#include <opencv2/core/persistence.hpp>

#include "estimator/io/dataset_reader.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "interop/ros/bag_export.hpp"
#include "interop/ros/bag_import.hpp"
#include "test_bags.hpp"

namespace gf::ros_interop {
namespace {

namespace fs = std::filesystem;
using testing::smallCalibration;

bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

// Compares one measurement from the dataset with one from the bag (all fields the bag carries).
void expectSame(const Measurement& a, const Measurement& b) {
  ASSERT_EQ(a.index(), b.index());
  EXPECT_EQ(timeOf(a), timeOf(b));
  if (const auto* i = std::get_if<ImuSample>(&a)) {
    EXPECT_EQ(i->gyro, std::get<ImuSample>(b).gyro);
    EXPECT_EQ(i->acc, std::get<ImuSample>(b).acc);
  } else if (const auto* w = std::get_if<WheelSample>(&a)) {
    EXPECT_EQ(w->v_mps, std::get<WheelSample>(b).v_mps);
    EXPECT_EQ(w->omega_radps, std::get<WheelSample>(b).omega_radps);
  } else if (const auto* f = std::get_if<RgbdFrame>(&a)) {
    EXPECT_TRUE(sameImage(f->rgb, std::get<RgbdFrame>(b).rgb));
    EXPECT_TRUE(sameImage(f->depth, std::get<RgbdFrame>(b).depth));
  }
}

TEST(BagExport, ImportGivesTheDatasetStreamBitForBit) {
  const std::string dir = testing::tempDir("export");
  const std::string ds = testing::writeTinyDataset(dir + "/ds", smallCalibration());
  for (const std::string enc : {"bgr8", "rgb8"}) {
    ExportOptions o;
    o.color_encoding = enc;
    const std::string bag = dir + "/tiny_" + enc + ".bag";
    const ExportStats st = exportDatasetToBag(ds, bag, o);
    EXPECT_EQ(st.imu, 201u);
    EXPECT_EQ(st.odom, 26u);
    EXPECT_EQ(st.frames, 11u);
    EXPECT_EQ(st.truth, 101u);
    EXPECT_FALSE(fs::exists(bag + ".tmp"));
    DatasetReader dr(ds);
    BagReader br(bag, dr.calibration());
    Measurement a, b;
    std::size_t n = 0;
    while (dr.next(a)) {
      ASSERT_TRUE(br.next(b)) << "bag stream ended after " << n;
      expectSame(a, b);
      ++n;
    }
    EXPECT_FALSE(br.next(b));
    EXPECT_EQ(n, 201u + 26u + 11u);
    ASSERT_EQ(br.truth().size(), 101u);
    EXPECT_NEAR(br.truth()[100].t, 1.0, 1e-12);
    EXPECT_NEAR(br.truth()[100].T.p.x(), 0.5, 1e-12);
  }
}

TEST(BagExport, WritesAGroundFusionConfigThatOpenCvReads) {
  const std::string dir = testing::tempDir("config");
  const Calibration c = smallCalibration();
  const std::string ds = testing::writeTinyDataset(dir + "/ds", c);
  const ExportStats st = exportDatasetToBag(ds, dir + "/run.bag");
  ASSERT_EQ(st.config_path, dir + "/run_groundfusion.yaml");
  cv::FileStorage fsr(st.config_path, cv::FileStorage::READ);
  ASSERT_TRUE(fsr.isOpened());
  EXPECT_EQ(int(fsr["w_replace"]), 0);
  EXPECT_EQ(int(fsr["show_track"]), 0);
  EXPECT_EQ(std::string(fsr["imu_topic"]), "/camera/imu");
  EXPECT_EQ(std::string(fsr["image1_topic"]), "/camera/aligned_depth_to_color/image_raw");
  EXPECT_EQ(int(fsr["image_width"]), 32);
  EXPECT_DOUBLE_EQ(double(fsr["acc_n"]), c.acc_n);
  EXPECT_DOUBLE_EQ(double(fsr["wheel_velocity_noise_sigma"]), c.wheel_v_n);
  cv::Mat T_ic, T_io;
  fsr["body_T_cam0"] >> T_ic;
  fsr["body_T_wheel"] >> T_io;
  ASSERT_EQ(T_ic.rows, 4);
  const Eigen::Matrix4d M = c.T_i_c.iso().matrix();
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(T_ic.at<double>(r, k), M(r, k), 1e-15) << r << "," << k;
  EXPECT_NEAR(T_io.at<double>(0, 3), 0.05, 1e-15);
  EXPECT_TRUE(fs::is_directory(std::string(fsr["output_path"])));  // else the node loses vio.txt
  cv::FileStorage cam(dir + "/" + std::string(fsr["cam0_calib"]), cv::FileStorage::READ);
  ASSERT_TRUE(cam.isOpened());
  EXPECT_EQ(std::string(cam["model_type"]), "PINHOLE");
  EXPECT_DOUBLE_EQ(double(cam["projection_parameters"]["fx"]), 30.0);
}

TEST(BagExport, RejectsABadDatasetWithoutLeavingABag) {
  const std::string dir = testing::tempDir("bad_ds");
  EXPECT_THROW(exportDatasetToBag(dir + "/nothing", dir + "/x.bag"), InputError);
  EXPECT_FALSE(fs::exists(dir + "/x.bag"));
  EXPECT_FALSE(fs::exists(dir + "/x.bag.tmp"));
}

}  // namespace
}  // namespace gf::ros_interop
