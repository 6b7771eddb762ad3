# Default estimator configuration (Ground-Fusion / VINS-Fusion values). Keys = members of
# gf::EstimatorOptions (estimator/backend/estimator_options.hpp); every key is optional,
# unknown keys are errors. Override on the command line with key=value (e.g. use_wheel=false).

# sliding window
window_size: 10                # keyframes kept between solves
keyframe_parallax_px: 10.0     # mean parallax for a keyframe, px at focal 600
min_tracked_for_keyframe: 20   # fewer tracked features -> keyframe
gauge_hold: always             # hold frame 0's x, y, yaw after each solve: off | no_landmarks | always
gauge_hold_prior: true         # move the marginalization prior with the hold (false: ablation only)

# solver
trust_region: dogleg
linear_solver: DENSE_SCHUR
max_iterations: 8
# Wall-clock budget per solve. A budget that is ever hit makes results depend on machine load,
# so the testbed default is deterministic (max_iterations bounds the work instead); set 0.04
# (the paper's 40 ms) for real-time deployment on a robot.
max_solver_time_s: 10.0
num_threads: 1                 # deterministic

# visual
visual_sigma_px: 1.5           # px at focal 600
huber: 1.0
outlier_reproj_px: 3.0         # px at focal 600
min_depth_m: 0.1
max_depth_m: 10.0
depth_noise_k: 0.0025         # depth std = k d^2 + c (1/m)
depth_noise_c: 0.003          # (m)
max_landmarks: 150
min_obs_for_landmark: 2

# sensors
use_wheel: true
use_depth: true
# Replace the wheel's yaw rate by the IMU gyro z (Ground-Fusion's option). Off by default here:
# the gyro-wheel preintegration is built once with the bias estimate of its creation time (no
# bias Jacobian), and on office3 it measured worse than the encoder yaw rate (quick ATE 0.030 vs
# 0.017 m, full 0.051 vs 0.031 m). The ablation variant `imu_gyro_wheel` turns it on.
imu_gyro_for_wheel: false
use_planar: true
roll_n: 0.05                   # rad
pitch_n: 0.05                  # rad
zpw_n: 0.05                    # m
estimate_extrinsic: false
marg_schur_landmarks: true     # fast landmark elimination in marginalization
# noise: negative = from the calibration file
acc_n: -1
gyr_n: -1
acc_w: -1
gyr_w: -1
wheel_v_n: -1
wheel_w_n: -1

# initialization
init_still_acc_std: 0.05       # acc spread above the noise floor, m/s^2
init_still_gyr_std: 0.01       # gyro spread above the noise floor, rad/s
init_still_gyr_max: 0.05       # |mean gyro|, rad/s
init_still_wheel_mps: 0.01     # m/s
init_still_parallax_px: 0.5    # px at focal 600
init_still_time_s: 0.5         # s
init_visual_min_frames: 8
init_min_depth_points: 15

# failure detection
fail_max_ba: 2.5               # m/s^2
fail_max_bg: 1.0               # rad/s
fail_max_jump_m: 5.0           # m
fail_min_features: 8
fail_max_speed_mps: 20.0       # |v| above -> reset, m/s (sanity bound: pushes reach 13 m/s)
fail_wheel_excess_mps: 1.0     # |v| above the wheel speed by this (m/s) ...
fail_wheel_excess_s: 4.0       # ... for longer than this (s) -> reset (a push skids ~3 s)

# sensor outages: dead reckoning while the camera / IMU is out, IMU gap detection
dead_reckoning: true
camera_lost_periods: 1.5       # no image for this many frame periods -> camera_lost
camera_gap_reset_s: 10.0       # longer camera gap -> reset and re-initialization, s
imu_gap_max_s: 0.1             # IMU sample gap above -> imu_lost, frame dropped, reset, s
tip_over_deg: 45.0             # tilt above (0.5 s) -> tipped_over: no init, position held until upright; 0 off

# corner cases (estimator/monitors)
# Motion classifier: stationary when >= 2 of {IMU GLRT G < beta, wheel displacement per image
# W < eta, mean parallax V < theta}. beta = 20: G of a resting IMU averages 6 (chi2 per sample
# in units of the calibrated per-sample noise) with std ~1 over one 15 Hz interval; 0.2 m/s^2 of
# acceleration or 0.1 rad/s of turning already doubles it. eta, theta: the paper's 1 mm, 0.5 px.
use_zupt: true                 # zero-velocity factors while stationary (after init)
zupt_drop_wheel: true          # stationary (IMU + vision) but the wheels turn: drop the wheel factor
still_horizon: true            # while stationary, the anomaly / parallax horizon starts at the stop
                               # (lowspeed quick: a false carpet alarm 0.2 s into a stop ended the ZUPT)
zupt_glrt_threshold: 20.0      # beta
zupt_wheel_disp_m: 0.001       # eta, m per image interval
zupt_parallax_px: 0.5          # theta, px at focal 600: MEDIAN parallax of depth-valid features
                               # between the newest frame and the horizon start (wheel_anomaly_horizon_s);
                               # parked robots measure 0.02-0.05 px (anomaly quick, t < 3 s)
zupt_min_frames: 3             # consecutive stationary intervals before ZUPT starts
zupt_vel_sigma: 0.01           # m/s
zupt_pos_sigma: 0.002          # m, still relative pose
zupt_rot_sigma: 0.002          # rad, still relative pose
# Wheel anomaly: |dp_wheel - dp_imu| between consecutive images > epsilon -> drop wheel factor
use_wheel_anomaly: true
wheel_anomaly_m: 0.015         # epsilon at 15 Hz (paper 0.015-0.02 m)
wheel_anomaly_ref_dt_s: 0.0666667  # epsilon scales linearly for longer intervals, s
# Horizon check (a steady carpet drag is invisible in one interval once ZUPT holds v = 0): the
# IMU alone is propagated from the window frame >= horizon back (<= 4x when parked windows hold
# merged intervals) and compared with the chained wheel poses. Flag when the horizon mismatch >
# epsilon + excess * (T - 1/15 s) AND the newest interval's mismatch (IMU velocity propagated
# over the horizon) > min_last. Measured on office3 quick (seed 3, 293 frames, normal drive):
# horizon mismatch p50/p99/max 0.0034/0.011/0.012 m over T ~ 0.45 s (rate <= 0.026 m/s),
# newest-interval mismatch p99/max 0.0028/0.0030 m -> threshold at T = 0.45 s is 0.026 m (2x the
# max) and min_last 0.005 m (1.7x the max); a 0.15 m/s
# drag gives 0.01 m per interval and 0.0375 m over its 0.5 s ramp.
wheel_anomaly_horizon_s: 0.5
# office3 normal drive needs excess >= 0.027 m/s for zero false alarms -> 0.04. When vision moves
# (median horizon parallax >= theta) but the wheels stand still (< eta), the carpet signature,
# 0.015 m/s and half min_last: the 0.15 m/s drag onset is then flagged 0.4-0.47 s after it starts
# (0.03 gave 0.67 s), and mid-drag frames whose velocity estimate lags (newest-interval
# mismatch 0.004-0.005 m, anomaly quick) are no longer missed.
wheel_anomaly_excess_mps: 0.04
wheel_anomaly_excess_still_mps: 0.015
wheel_anomaly_min_last_m: 0.005
# Moving-consistency check: mean reprojection residual of a landmark's predicted observations
# > dynamic_reproj_px (px at focal 600) or 3-D error > dynamic_err3d_m -> dynamic, removed
use_consistency_check: true
dynamic_reproj_px: 10.0       # 6 px (2026-12-14) cost the full GNSS runs: campus_opensky ENU 0.38 -> 1.21 m, tree 0.73 -> 1.07 m
# Relative bound: dynamic_median_k x the median residual of the check (the frame's common
# prediction error), clamped to [dynamic_reproj_min_px, dynamic_reproj_px]; 0 = fixed bound
dynamic_median_k: 6.0
dynamic_reproj_min_px: 6.0
dynamic_err3d_m: 2.0
# Depth validation: camera depth used only in [min_depth_m, max_depth_m] (else triangulated);
# where it agrees with the two-view triangulated depth the inverse depth is held constant
use_depth_validation: true
depth_agree_sigmas: 3.0        # in camera-depth stds (depth_noise_k d^2 + depth_noise_c)
depth_min_parallax_deg: 3.0    # triangulation angle needed, deg
# Wheel-dynamic init: moving with too few features (or visual init failing) -> wheel + gyro
use_wheel_dynamic_init: true
init_wheel_min_frames: 5
init_wheel_max_features: 20    # mean depth-valid features per frame below -> too few for vision
init_wheel_timeout_s: 3.0      # or visual init still failing after this long, s
init_wheel_min_dist_m: 0.05    # wheel distance over the window, m
# Init-mode decision (#7): features are counted only with a valid camera depth (a covered or
# black lens still yields static fixed-pattern corners without depth); aggressive motion is a
# median |gyro| over the window above gamma (rad/s: blur depends on the physical rate; the GLRT
# is in IMU-noise units). Measured: office3 start ~0.05 rad/s, motionblur3 1.5 rad/s turns.
init_aggressive_gyr_radps: 1.0
# Track survival (#7): of the tracks KLT follows into a frame, the share that pass flow-back and
# RANSAC, mean over the window. Below this the view is image noise (wall2's plain walls give
# Shi-Tomasi corners that die within a frame or two): wheel-dynamic init, and no visual landmark
# in the solve until it rises again (visual_unreliable_start / _end). Measured over the init
# windows of 20 scenarios: textured views 0.80-0.97 (quick 320x240 and full 640x480), wall2
# 0.51, hall1 full 0.56. wall2 full ATE 1.82 -> 0.22 m; motionblur3 full 0.019 -> 0.041 m
# (gated 4.6-7.6 s, where the blurred view's tracks fail flow-back). 0: off.
min_track_survival: 0.65

tracker:
  max_features: 150
  min_distance_px: 30
  flow_back: true
  flow_back_max_px: 0.5
  ransac: true
  ransac_px: 1.0

# Tightly-coupled GNSS (estimator/gnss_fusion, issue #8): used only when the run supplies
# ephemerides (a scenario with sensors.gnss). Off by default for now: on campus_opensky --quick
# it gives ENU 0.67 m horizontal but ~2 m vertical RMSE, and the GNSS vertical pulls the local
# z (local ATE 1.17 m vs 0.13 m without); enable with a config copy (enable: true).
gnss:
  enable: false
  antenna_in_imu_m: [-0.15, -0.02, 0.33]  # robot.xml: gnss site (-0.20 0 0.45) - imu site (-0.05 0.02 0.12)
  elevation_mask_deg: 30.0     # paper
  max_pr_std_m: 2.0            # reported pseudorange std above -> rejected, m
  max_dopp_std_hz: 2.0         # reported Doppler std above -> rejected, Hz
  min_track_count: 5           # tracked epochs below -> rejected
  min_cn0_dbhz: 25.0           # dB-Hz
  use_residual_check: true     # RAIM-like test against the current estimate (NLOS)
  residual_max_m: 8.0
  lowspeed_mps: 0.3            # estimated speed at the epoch below -> epoch gated
  pr_sigma_m: 0.3              # added zenith code std, m (/ sin el), on top of the reported std
                               # (anchor filter: campus_opensky full ENU 0.399 m with 0.3; 2.0 suited the window-coupled mode)
  dopp_sigma_mps: 0.05         # added zenith range-rate std, m/s (/ sin el)
