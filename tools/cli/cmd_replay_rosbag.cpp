// groundfusion replay-rosbag: the estimator and the scenario's checks on a ROS 1 bag (a real
// robot's or an exported one), with calibration from our calibration YAML. Built only with
// GF_BUILD_ROS.
#include <filesystem>

#include "estimator/io/atomic_file.hpp"
#include "estimator/types/calibration.hpp"
#include "interop/ros/bag_import.hpp"
#include "interop/ros/vins_calib.hpp"
#include "scenarios/run/runner.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/run_common.hpp"

namespace gf::cli {
namespace {

// A bag as a run's measurement source: ground truth from the bag's pose topic, the fault
// timeline and truth labels from their topics when an export put them there.
class BagSource : public MeasurementSource {
 public:
  /// labels_path: where the bag's label lines are written for the evaluation (the run folder's
  /// labels.csv), when it has them.
  BagSource(const std::string& bag, const Calibration& c, const ros_interop::ImportOptions& o,
            const std::string& labels_path)
      : reader_(bag, c, o), total_(reader_.count()) {
    for (const auto& f : reader_.faults()) faults_.push_back({f.type, f.start_s, f.end_s});
    if (reader_.labelLines().empty()) return;
    writeFileAtomically(labels_path, [&](std::ostream& out) {
      for (const auto& l : reader_.labelLines()) out << l << "\n";
    });
    labels_ = labels_path;
  }
  bool next(std::vector<Measurement>& out) override {
    Measurement m;
    if (!reader_.next(m)) return false;
    out.push_back(std::move(m));
    ++delivered_;
    return true;
  }
  const Calibration& calibration() const override { return reader_.calibration(); }
  std::vector<StampedPose> truth() const override { return reader_.truth(); }
  std::vector<sim::FaultEvent> faults() const override { return faults_; }
  bool hasFaultTimeline() const override { return reader_.hasFaultTimeline(); }
  std::string labelsPath() const override { return labels_; }
  double progress() const override { return total_ ? double(delivered_) / double(total_) : 1.0; }

 private:
  ros_interop::BagReader reader_;
  std::size_t total_ = 0, delivered_ = 0;
  std::vector<sim::FaultEvent> faults_;
  std::string labels_;  // empty: the bag has no label topic
};

void addTopicOptions(CLI::App* cmd, ros_interop::ImportOptions& o) {
  cmd->add_option("--rgb-topic", o.topics.rgb, "Colour topic (Image rgb8/bgr8/mono8 or CompressedImage)")->capture_default_str();
  cmd->add_option("--depth-topic", o.topics.depth, "Aligned depth topic (Image 16UC1 mm or 32FC1 m)")->capture_default_str();
  cmd->add_option("--imu-topic", o.topics.imu, "IMU topic (sensor_msgs/Imu)")->capture_default_str();
  cmd->add_option("--odom-topic", o.topics.odom, "Wheel odometry topic (nav_msgs/Odometry)")->capture_default_str();
  cmd->add_option("--truth-topic", o.topics.ground_truth, "Ground truth (geometry_msgs/PoseStamped, optional)")->capture_default_str();
  cmd->add_option("--pair-tolerance", o.pair_tolerance_s, "Colour/depth pairing tolerance, s")->capture_default_str();
  cmd->add_flag("--rebase-time", o.rebase_time, "Subtract the first stamp (bags with Unix-epoch stamps)");
}

void setupReplayRosbag(CLI::App& app, int& rc) {
  auto args = std::make_shared<ScenarioArgs>();
  auto bag = std::make_shared<std::string>();
  auto calib = std::make_shared<std::string>();
  auto opts = std::make_shared<ros_interop::ImportOptions>();
  CLI::App* cmd = app.add_subcommand("replay-rosbag", "Run the estimator and checks on a ROS 1 bag");
  cmd->add_option("bag", *bag, "ROS 1 bag file")->required()->check(CLI::ExistingFile);
  auto vins = std::make_shared<std::string>();
  CLI::Option* c_opt = cmd->add_option("--calibration", *calib, "Calibration YAML (our format, e.g. a dataset's calibration.yaml)")
                           ->check(CLI::ExistingFile);
  CLI::Option* v_opt = cmd->add_option("--vins-config", *vins, "Or: a Ground-Fusion/VINS node config (calibration converted)")
                           ->check(CLI::ExistingFile);
  c_opt->excludes(v_opt);
  v_opt->excludes(c_opt);
  cmd->add_option("--scenario", args->scenario, "Scenario YAML (estimator config and checks)")
      ->required()->check(CLI::ExistingFile);
  addScenarioOptions(cmd, *args);
  addTopicOptions(cmd, *opts);
  cmd->callback([args, bag, calib, vins, opts, &rc] {
    if (calib->empty() && vins->empty()) throw CLI::RequiredError("--calibration or --vins-config");
    const Scenario s = loadFromArgs(*args);
    const Calibration c = calib->empty() ? ros_interop::calibrationFromVinsConfig(*vins) : loadCalibration(*calib);
    RunOptions ro;
    ro.out_dir = args->out.empty() ? outDir(*args, s) + "-rosbag" : args->out;
    std::filesystem::create_directories(ro.out_dir);
    BagSource source(*bag, c, *opts, (std::filesystem::path(ro.out_dir) / "labels.csv").string());
    ro.progress = !args->quiet;
    ro.baselines = !args->no_baselines;
    ro.require_all = args->require_all;
    rc = printOutcome(runScenario(s, source, ro), ro.out_dir);
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(replay_rosbag, gf::cli::setupReplayRosbag);
