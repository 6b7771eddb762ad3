// writeLinePlot: series colours are 0xRRGGBB (matplotlib's hex), drawn as such in the PNG.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "scenarios/report/plots.hpp"

namespace gf {
namespace {

// Number of pixels within 30 (per channel) of the colour 0xRRGGBB.
int pixelsNear(const cv::Mat& bgr, int rgb) {
  const int r = rgb >> 16 & 255, g = rgb >> 8 & 255, b = rgb & 255;
  int n = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      n += std::abs(p[0] - b) < 30 && std::abs(p[1] - g) < 30 && std::abs(p[2] - r) < 30;
    }
  return n;
}

TEST(LinePlot, SeriesColourIsRgbHex) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "gf_line_plot_test.png").string();
  PlotSeries red{"red", {{0, 0}, {1, 1}, {2, 0}}, 0xff0000};
  writeLinePlot(path, "colours", "x", "y", {red}, false, 320, 240);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << path;
  EXPECT_GT(pixelsNear(img, 0xff0000), 100);  // the line and its legend swatch are red ...
  EXPECT_EQ(pixelsNear(img, 0x0000ff), 0);    // ... not blue (the swapped channel order)
  std::remove(path.c_str());
}

}  // namespace
}  // namespace gf
