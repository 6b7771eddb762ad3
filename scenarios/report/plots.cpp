#include "scenarios/report/plots.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include "estimator/io/atomic_file.hpp"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace gf {
namespace {

struct Box {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  void add(const Eigen::Vector2d& p) {
    x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
  }
};

// 0xRRGGBB -> OpenCV (B, G, R).
cv::Scalar bgr(int rgb) { return cv::Scalar(rgb & 255, rgb >> 8 & 255, rgb >> 16 & 255); }

Box dataBox(const std::vector<PlotSeries>& series, bool equal_axes, double aspect) {
  Box b;
  for (const auto& s : series)
    for (const auto& p : s.xy) b.add(p);
  if (b.x0 > b.x1) b = {0, 1, 0, 1};
  const double mx = std::max(1e-6, 0.05 * (b.x1 - b.x0)), my = std::max(1e-6, 0.05 * (b.y1 - b.y0));
  b.x0 -= mx; b.x1 += mx; b.y0 -= my; b.y1 += my;
  if (equal_axes) {  // grow the narrow side so one metre is as long on both axes
    const double w = b.x1 - b.x0, h = b.y1 - b.y0;
    if (w / h < aspect) { const double d = (h * aspect - w) / 2; b.x0 -= d; b.x1 += d; }
    else { const double d = (w / aspect - h) / 2; b.y0 -= d; b.y1 += d; }
  }
  return b;
}

double niceStep(double range) {
  const double raw = range / 6.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) if (m * mag >= raw) return m * mag;
  return 10 * mag;
}

}  // namespace

void writeLinePlot(const std::string& path, const std::string& title, const std::string& xlabel,
                   const std::string& ylabel, const std::vector<PlotSeries>& series,
                   bool equal_axes, int width, int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int L = 70, R = 20, T = 40, B = 50;
  const cv::Rect area(L, T, width - L - R, height - T - B);
  const Box b = dataBox(series, equal_axes, double(area.width) / area.height);
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(int(L + (p.x() - b.x0) / (b.x1 - b.x0) * area.width),
                     int(T + area.height - (p.y() - b.y0) / (b.y1 - b.y0) * area.height));
  };
  const auto grey = cv::Scalar(225, 225, 225), black = cv::Scalar(0, 0, 0);
  for (int axis = 0; axis < 2; ++axis) {  // grid lines and tick labels
    const double lo = axis ? b.y0 : b.x0, hi = axis ? b.y1 : b.x1, st = niceStep(hi - lo);
    for (double v = std::ceil(lo / st) * st; v <= hi; v += st) {
      const cv::Point a = axis ? px({b.x0, v}) : px({v, b.y0});
      const cv::Point c = axis ? px({b.x1, v}) : px({v, b.y1});
      cv::line(img, a, c, grey, 1);
      const std::string label = fmt::format("{:g}", std::abs(v) < st * 1e-6 ? 0.0 : v);
      const cv::Point at = axis ? cv::Point(5, a.y + 5) : cv::Point(a.x - 10, height - B + 20);
      cv::putText(img, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
    }
  }
  cv::rectangle(img, area, black, 1);
  for (const auto& s : series)
    for (std::size_t i = 1; i < s.xy.size(); ++i)
      cv::line(img, px(s.xy[i - 1]), px(s.xy[i]), bgr(s.color_rgb), 2, cv::LINE_AA);
  for (std::size_t i = 0; i < series.size(); ++i) {  // legend
    const cv::Point at(L + 10, T + 20 + 20 * int(i));
    cv::line(img, at, at + cv::Point(25, 0), bgr(series[i].color_rgb), 3);
    cv::putText(img, series[i].label, at + cv::Point(32, 5), cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  }
  cv::putText(img, title, cv::Point(L, 25), cv::FONT_HERSHEY_SIMPLEX, 0.65, black, 1, cv::LINE_AA);
  cv::putText(img, xlabel, cv::Point(L + area.width / 2 - 30, height - 10), cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  cv::putText(img, ylabel, cv::Point(5, T - 8), cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error(path + ": cannot encode PNG");
  writeFileAtomically(path, [&](std::ostream& o) {
    o.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  });
}

}  // namespace gf
