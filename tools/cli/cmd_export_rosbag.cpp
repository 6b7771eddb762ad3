// groundfusion export-rosbag: a recorded dataset as a ROS 1 bag (Ground-Fusion / VINS / GVINS
// topics) plus the Ground-Fusion node configuration next to it. Built only with GF_BUILD_ROS.
#include <chrono>
#include <iostream>

#include <fmt/format.h>

#include "estimator/io/dataset_reader.hpp"
#include "interop/ros/bag_export.hpp"
#include "sim/faults/fault_params.hpp"
#include "tools/cli/commands.hpp"

namespace gf::cli {
namespace {

void setupExportRosbag(CLI::App& app, int& rc) {
  auto dataset = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto opts = std::make_shared<ros_interop::ExportOptions>();
  auto no_config = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("export-rosbag", "Write a dataset as a ROS 1 bag for Ground-Fusion/VINS/GVINS");
  cmd->add_option("dataset", *dataset, "Dataset folder (from record)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", *out, "Bag file to write (FILE.bag)")->required();
  cmd->add_option("--color-encoding", opts->color_encoding, "Colour image encoding")
      ->check(CLI::IsMember({"bgr8", "rgb8"}))->capture_default_str();
  cmd->add_option("--compression", opts->compression, "Bag chunk compression")
      ->check(CLI::IsMember({"none", "lz4", "bz2"}))->capture_default_str();
  cmd->add_option("--nav", opts->nav_path, "RINEX navigation file for the ephemeris topics (default: DATASET/gnss/nav.rnx)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-config", *no_config, "Do not write the Ground-Fusion configuration next to the bag");
  cmd->add_option("--peer-set", opts->peer_sets,
                  "Override a key of the generated Ground-Fusion config: key=value (repeatable; e.g. "
                  "wdetect=0, multiple_thread=0, gnss_enable=0)");
  cmd->callback([dataset, out, opts, no_config, &rc] {
    opts->write_config = !*no_config;
    // The peer's wheel-anomaly detection: on exactly when the recording has a wheel fault
    // (measured with the original: on, it flags a clean office drive; off, it fails the carpet
    // and suspension cases); --peer-set wdetect=... overrides.
    const DatasetReader reader(*dataset);
    for (const auto& f : reader.faults()) opts->peer_wdetect = opts->peer_wdetect || sim::isPhysicalFault(f.type);
    const auto t0 = std::chrono::steady_clock::now();
    const ros_interop::ExportStats st = ros_interop::exportDatasetToBag(*dataset, *out, *opts);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << fmt::format("bag written to {} in {:.2f} s: {} imu, {} odom, {} rgb + {} depth, {} ground truth "
                             "(body and IMU), {} faults, {} label rows, {} gnss epochs, {} + {} ephemerides, {} iono\n",
                             *out, s, st.imu, st.odom, st.frames, st.frames, st.truth, st.faults, st.labels,
                             st.gnss_meas, st.gnss_ephem, st.gnss_glo_ephem, st.gnss_iono);
    if (!st.config_path.empty()) std::cout << "Ground-Fusion config: " << st.config_path << "\n";
    rc = 0;
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(export_rosbag, gf::cli::setupExportRosbag);
