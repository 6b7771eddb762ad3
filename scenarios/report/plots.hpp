// PNG plots of a run, drawn with OpenCV (no Python needed): top-down trajectories and the
// position error over time.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace gf {

struct PlotSeries {
  std::string label;
  std::vector<Eigen::Vector2d> xy;   // points in plot units
  int color_rgb = 0;                 // 0xRRGGBB (as in matplotlib: 0x1f77b4 is its blue)
};

/// Line plot with axes, ticks, legend. `equal_axes` keeps metres square (trajectories).
void writeLinePlot(const std::string& path, const std::string& title, const std::string& xlabel,
                   const std::string& ylabel, const std::vector<PlotSeries>& series,
                   bool equal_axes, int width = 800, int height = 600);

}  // namespace gf
