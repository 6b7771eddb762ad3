#include "sim/robot/robot_calibration.hpp"

#include <algorithm>
#include <cmath>

namespace gf::sim {

CameraIntrinsics intrinsicsFromFovy(const mjModel* m, int camera_id, int width, int height) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  const double fovy = m->cam_fovy[camera_id] * M_PI / 180.0;
  k.fy = 0.5 * height / std::tan(0.5 * fovy);
  k.fx = k.fy;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Calibration buildCalibration(const mjModel* m, const mjData* d, const DiffDriveRobot& robot,
                             const SimConfig& cfg, const CameraIntrinsics& cam,
                             double wheel_speed_quantum_mps) {
  Calibration c;
  c.cam = cam;
  c.cam.depth_min_m = cfg.camera.depth_min_m;
  c.cam.depth_max_m = cfg.camera.depth_max_m;
  c.T_b_i = robot.T_b_imu(d);
  const Pose T_i_b = c.T_b_i.inverse();
  c.T_i_c = T_i_b * robot.T_b_cam_optical(d);
  c.T_i_o = T_i_b;  // the wheel-odometer frame is the body frame
  c.acc_n = cfg.imu.acc_n;
  c.gyr_n = cfg.imu.gyr_n;
  c.acc_w = cfg.imu.acc_w;
  c.gyr_w = cfg.imu.gyr_w;
  c.imu_rate_hz = cfg.imu.rate_hz;
  // Wheel noise: configured noise plus tick quantisation (uniform, std q/sqrt(12) per end of
  // the difference), floored at the Calibration defaults because quantisation alone would
  // understate a real odometer (tyre deformation, small slips).
  const double q_v = wheel_speed_quantum_mps / std::sqrt(6.0);
  const double nominal_track = robot.track() * (1.0 + cfg.wheel.track_error);
  const double q_w = 2.0 * q_v / nominal_track;
  c.wheel_v_n = std::max(c.wheel_v_n, std::hypot(cfg.wheel.v_noise_std, q_v));
  c.wheel_w_n = std::max(c.wheel_w_n, std::hypot(cfg.wheel.omega_noise_std, q_w));
  c.wheel_rate_hz = cfg.wheel.rate_hz;
  c.gravity = std::sqrt(m->opt.gravity[0] * m->opt.gravity[0] +
                        m->opt.gravity[1] * m->opt.gravity[1] +
                        m->opt.gravity[2] * m->opt.gravity[2]);
  return c;
}

}  // namespace gf::sim
