#include "estimator/frontend/depth_association.hpp"

#include <gtest/gtest.h>

#include "estimator/frontend/tracker_options.hpp"
#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

TEST(DepthAssociation, ConstantAndOutOfRange) {
  cv::Mat d(48, 64, CV_16UC1, cv::Scalar(2345));
  EXPECT_DOUBLE_EQ(depthAt(d, cv::Point2f(10.4f, 20.6f), 0.3, 6.0), 2.345);
  EXPECT_DOUBLE_EQ(depthAt(d, cv::Point2f(0.f, 0.f), 0.3, 6.0), 2.345);  // 4 valid at corner
  d.setTo(7000);
  EXPECT_EQ(depthAt(d, cv::Point2f(10.f, 20.f), 0.3, 6.0), 0.0);  // beyond max
  d.setTo(250);
  EXPECT_EQ(depthAt(d, cv::Point2f(10.f, 20.f), 0.3, 6.0), 0.0);  // below min
  d.setTo(0);
  EXPECT_EQ(depthAt(d, cv::Point2f(10.f, 20.f), 0.3, 6.0), 0.0);  // invalid
  EXPECT_EQ(depthAt(cv::Mat(), cv::Point2f(10.f, 20.f), 0.3, 6.0), 0.0);
}

TEST(DepthAssociation, MedianIgnoresZerosAndNeedsThreeValid) {
  cv::Mat d(10, 10, CV_16UC1, cv::Scalar(0));
  d.at<std::uint16_t>(5, 5) = 1000;
  d.at<std::uint16_t>(4, 4) = 3000;
  EXPECT_EQ(depthAt(d, cv::Point2f(5.f, 5.f), 0.3, 6.0), 0.0);  // only 2 valid
  d.at<std::uint16_t>(6, 6) = 1100;
  EXPECT_DOUBLE_EQ(depthAt(d, cv::Point2f(5.2f, 4.8f), 0.3, 6.0), 1.1);  // median of 1000,1100,3000
  d.at<std::uint16_t>(6, 4) = 9000;  // out of range: ignored
  EXPECT_DOUBLE_EQ(depthAt(d, cv::Point2f(5.f, 5.f), 0.3, 6.0), 1.1);
  // Rounding: uv (6.6, 5) centres the patch on column 7, which sees only (6,6).
  EXPECT_EQ(depthAt(d, cv::Point2f(6.6f, 5.f), 0.3, 6.0), 0.0);
}

TEST(TrackerOptions, LoadsKnownKeysAndRejectsBadValues) {
  YAML::Node n = YAML::Load("max_features: 200\nflow_back: false\nransac_px: 2.0\nequalize: true\n");
  StrictMap m(n, "front.yaml");
  TrackerOptions o;
  loadTrackerOptions(m, o);
  EXPECT_NO_THROW(m.finish());
  EXPECT_EQ(o.max_features, 200);
  EXPECT_FALSE(o.flow_back);
  EXPECT_DOUBLE_EQ(o.ransac_px, 2.0);
  EXPECT_TRUE(o.equalize);
  EXPECT_EQ(o.min_distance_px, 30);  // default kept

  YAML::Node bad = YAML::Load("max_features: -3\n");
  StrictMap mb(bad, "front.yaml");
  TrackerOptions ob;
  EXPECT_THROW(loadTrackerOptions(mb, ob), InputError);

  YAML::Node unk = YAML::Load("max_feature: 10\n");
  StrictMap mu(unk, "front.yaml");
  TrackerOptions ou;
  loadTrackerOptions(mu, ou);
  EXPECT_THROW(mu.finish(), InputError);

  YAML::Node rng = YAML::Load("depth_min_m: 5\ndepth_max_m: 4\n");
  StrictMap mr(rng, "front.yaml");
  EXPECT_THROW(loadTrackerOptions(mr, ou), InputError);
}

}  // namespace
}  // namespace gf
