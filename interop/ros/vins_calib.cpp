#include "interop/ros/vins_calib.hpp"

#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/core/persistence.hpp>

#include "estimator/io/strict_yaml.hpp"

namespace gf::ros_interop {
namespace {

cv::FileStorage openStorage(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": not a readable OpenCV YAML file: " + e.what());
  }
  if (!fs.isOpened()) throw InputError(path + ": cannot open (missing or not OpenCV YAML)");
  return fs;
}

double number(const cv::FileNode& parent, const std::string& key, const std::string& file) {
  const cv::FileNode n = parent[key];
  if (n.empty() || (!n.isReal() && !n.isInt())) throw InputError(file + ": key '" + key + "': expected a number");
  return double(n);
}

double numberOr(const cv::FileNode& parent, const std::string& key, double fallback, const std::string& file) {
  return parent[key].empty() ? fallback : number(parent, key, file);
}

Pose matrixPose(const cv::FileStorage& fs, const std::string& key, const std::string& file) {
  cv::Mat T;
  fs[key] >> T;
  if (T.rows != 4 || T.cols != 4) throw InputError(file + ": key '" + key + "': expected a 4x4 !!opencv-matrix");
  T.convertTo(T, CV_64F);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = T.at<double>(r, c);
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-3)
    throw InputError(file + ": key '" + key + "': rotation part is not orthonormal");
  return Pose(Eigen::Quaterniond(R), {T.at<double>(0, 3), T.at<double>(1, 3), T.at<double>(2, 3)});
}

void readCamera(const std::string& path, CameraIntrinsics& cam) {
  cv::FileStorage fs = openStorage(path);
  const std::string model = fs["model_type"].empty() ? "" : std::string(fs["model_type"]);
  cam.width = int(number(fs.root(), "image_width", path));
  cam.height = int(number(fs.root(), "image_height", path));
  if (model == "PINHOLE") {
    const cv::FileNode p = fs["projection_parameters"], d = fs["distortion_parameters"];
    cam.fx = number(p, "fx", path), cam.fy = number(p, "fy", path);
    cam.cx = number(p, "cx", path), cam.cy = number(p, "cy", path);
    cam.dist = {number(d, "k1", path), number(d, "k2", path), number(d, "p1", path), number(d, "p2", path)};
    const bool any = cam.dist[0] != 0 || cam.dist[1] != 0 || cam.dist[2] != 0 || cam.dist[3] != 0;
    cam.distortion = any ? "radtan" : "none";
    if (!any) cam.dist.clear();
  } else if (model == "KANNALA_BRANDT") {
    const cv::FileNode p = fs["projection_parameters"];
    cam.fx = number(p, "mu", path), cam.fy = number(p, "mv", path);
    cam.cx = number(p, "u0", path), cam.cy = number(p, "v0", path);
    cam.dist = {number(p, "k2", path), number(p, "k3", path), number(p, "k4", path), number(p, "k5", path)};
    cam.distortion = "equidistant";
  } else {
    throw InputError(path + ": key 'model_type': expected PINHOLE or KANNALA_BRANDT, got '" + model + "'");
  }
}

}  // namespace

Calibration calibrationFromVinsConfig(const std::string& config_path) {
  cv::FileStorage fs = openStorage(config_path);
  const cv::FileNode root = fs.root();
  Calibration c;
  if (fs["cam0_calib"].empty()) throw InputError(config_path + ": key 'cam0_calib': missing");
  const auto dir = std::filesystem::path(config_path).parent_path();
  readCamera((dir / std::string(fs["cam0_calib"])).string(), c.cam);
  c.cam.depth_max_m = numberOr(root, "depth_threshold", c.cam.depth_max_m, config_path);
  c.T_i_c = matrixPose(fs, "body_T_cam0", config_path);
  if (!fs["body_T_wheel"].empty()) c.T_i_o = matrixPose(fs, "body_T_wheel", config_path);
  c.acc_n = number(root, "acc_n", config_path);
  c.gyr_n = number(root, "gyr_n", config_path);
  c.acc_w = number(root, "acc_w", config_path);
  c.gyr_w = number(root, "gyr_w", config_path);
  c.gravity = numberOr(root, "g_norm", c.gravity, config_path);
  c.wheel_v_n = numberOr(root, "wheel_velocity_noise_sigma", c.wheel_v_n, config_path);
  c.wheel_w_n = numberOr(root, "wheel_gyro_noise_sigma", c.wheel_w_n, config_path);
  return c;
}

}  // namespace gf::ros_interop
