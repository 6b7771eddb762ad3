// The timeline figure of a run (error, features, detections with fault windows, motion
// statistics vs thresholds) drawn by tools/plot_run.py with Debian's python3-matplotlib.
#pragma once

#include <string>

namespace gf {

/// Runs `/usr/bin/python3 <data root>/tools/plot_run.py RUN_DIR --align MODE --title TITLE`,
/// which writes RUN_DIR/plots/timeline.png; its output goes to RUN_DIR/plots/timeline.log.
/// Returns false (and leaves no figure) when Python, matplotlib or the script is missing or
/// the script fails: the figure is optional, the run's results never depend on it.
/// GF_NO_TIMELINE_PLOT=1 in the environment skips it.
bool writeTimelinePlot(const std::string& run_dir, const std::string& align_mode, const std::string& title);

}  // namespace gf
