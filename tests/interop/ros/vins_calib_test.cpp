// Calibration from a Ground-Fusion/VINS config: the inverse of the generated config.
#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"
#include "interop/ros/gf_config.hpp"
#include "interop/ros/vins_calib.hpp"
#include "test_bags.hpp"

namespace gf::ros_interop {
namespace {

TEST(VinsCalib, ReadsBackTheGeneratedConfig) {
  const std::string dir = testing::tempDir("vins");
  Calibration c = testing::smallCalibration();
  c.cam.distortion = "radtan";
  c.cam.dist = {0.1, -0.2, 0.001, -0.002};
  c.acc_n = 0.02;
  c.wheel_w_n = 0.004;
  GroundFusionConfigOptions o;
  o.output_path = dir + "/out/";
  writeGroundFusionConfig(dir + "/gf.yaml", "gf_cam.yaml", c, o);
  const Calibration b = calibrationFromVinsConfig(dir + "/gf.yaml");
  EXPECT_EQ(b.cam.width, 32);
  EXPECT_EQ(b.cam.height, 24);
  EXPECT_EQ(b.cam.fx, c.cam.fx);
  EXPECT_EQ(b.cam.cy, c.cam.cy);
  EXPECT_EQ(b.cam.distortion, "radtan");
  EXPECT_EQ(b.cam.dist, c.cam.dist);
  EXPECT_NEAR((b.T_i_c.p - c.T_i_c.p).norm(), 0.0, 1e-15);
  EXPECT_NEAR(b.T_i_c.q.angularDistance(c.T_i_c.q), 0.0, 1e-12);
  EXPECT_NEAR((b.T_i_o.p - c.T_i_o.p).norm(), 0.0, 1e-15);
  EXPECT_EQ(b.acc_n, 0.02);
  EXPECT_EQ(b.gyr_w, c.gyr_w);
  EXPECT_EQ(b.wheel_w_n, 0.004);
  EXPECT_EQ(b.wheel_v_n, c.wheel_v_n);
  EXPECT_EQ(b.cam.depth_max_m, c.cam.depth_max_m);
}

TEST(VinsCalib, MissingKeyIsNamed) {
  const std::string dir = testing::tempDir("vins_bad");
  std::ofstream(dir + "/cam.yaml") << "%YAML:1.0\n---\nmodel_type: MEI\nimage_width: 10\nimage_height: 10\n";
  std::ofstream(dir + "/a.yaml") << "%YAML:1.0\ncam0_calib: \"cam.yaml\"\n";
  try {
    calibrationFromVinsConfig(dir + "/a.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("model_type"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/cam.yaml") << "%YAML:1.0\n---\nmodel_type: PINHOLE\nimage_width: 10\nimage_height: 10\n"
                                      "distortion_parameters: {k1: 0, k2: 0, p1: 0, p2: 0}\n"
                                      "projection_parameters: {fx: 5, fy: 5, cx: 4.5, cy: 4.5}\n";
  try {
    calibrationFromVinsConfig(dir + "/a.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body_T_cam0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gf::ros_interop
