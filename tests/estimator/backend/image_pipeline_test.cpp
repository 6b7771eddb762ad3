// The full image path: synthetic RGB-D images (textured blobs at the scene points, depth only
// on the blobs) -> FeatureTracker -> back-end, through Estimator::feedFrame.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "synthetic_scene.hpp"

namespace gf {
namespace {

RgbdFrame render(const test::Scene& s, double t) {
  RgbdFrame f;
  f.t_ns = toNs(t);
  f.rgb = cv::Mat(480, 640, CV_8UC3, cv::Scalar(110, 110, 110));
  f.depth = cv::Mat::zeros(480, 640, CV_16UC1);
  const Pose T_c_w = (s.T_w_i(t) * s.calib().T_i_c).inverse();
  for (std::size_t k = 0; k < s.points().size(); ++k) {
    const Eigen::Vector3d P = T_c_w * s.points()[k];
    if (P.z() < 0.3 || P.z() > 7.5) continue;
    const double u = 600 * P.x() / P.z() + 319.5, v = 600 * P.y() / P.z() + 239.5;
    if (u < 5 || u > 634 || v < 5 || v > 474) continue;
    const int g = 20 + static_cast<int>((k * 37) % 200);  // per-point grey level
    const cv::Point c(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
    cv::rectangle(f.rgb, c - cv::Point(3, 3), c + cv::Point(3, 3), cv::Scalar(g, g, g), cv::FILLED);
    cv::rectangle(f.rgb, c - cv::Point(1, 1), c + cv::Point(1, 1), cv::Scalar(255 - g, 255 - g, 255 - g), cv::FILLED);
    cv::rectangle(f.depth, c - cv::Point(3, 3), c + cv::Point(3, 3),
                  cv::Scalar(static_cast<double>(std::lround(P.z() * 1000))), cv::FILLED);
  }
  cv::GaussianBlur(f.rgb, f.rgb, cv::Size(3, 3), 0.8);
  return f;
}

TEST(ImagePipeline, FeedFrameInitialisesAndTracks) {
  test::SceneOptions so;
  so.duration_s = 6.0;
  so.n_points = 600;
  test::Scene scene(so);
  EstimatorOptions o;
  o.max_solver_time_s = 10;
  Estimator est(o, scene.calib());
  int resets = 0;
  scene.run(est, [&](double) {
    for (const Event& e : est.drainEvents()) resets += e.type == "reset";
  }, [&](double t) { return render(scene, t); });
  ASSERT_TRUE(est.initialized());
  EXPECT_EQ(resets, 0);
  const double e = test::ate(scene, est.trajectory());
  std::vector<double> fe, tot;
  for (const auto& t : est.timings()) {
    fe.push_back(t.frontend_ms);
    tot.push_back(t.total_ms);
  }
  std::sort(fe.begin(), fe.end());
  std::sort(tot.begin(), tot.end());
  std::printf("image pipeline: ATE %.4f m over %zu poses, median frontend %.2f ms, total %.2f ms\n", e,
              est.trajectory().size(), fe[fe.size() / 2], tot[tot.size() / 2]);
  EXPECT_LT(e, 0.05);
}

}  // namespace
}  // namespace gf
