# Campus open sky (GNSS, issue #5): a 150 m loop on the open lawn of the campus world with the
# simulated GNSS receiver on real broadcast ephemerides (ELKO, 2018-07-29).
name: campus_opensky
description: >
  Outdoor campus, 156 m rectangle loop at 1.2 m/s under open sky (buildings >= 25 m away).
  GNSS at 1 Hz (GPS + Galileo + BeiDou, real broadcast orbits shifted to the scenario epoch).
  Checks: ATE of the local RGB-D + IMU + wheel estimate, and the ENU RMSE (no alignment) of the
  tightly-coupled GNSS fusion (issue #8: <= 1.0 m and below SPP on >= 120 s, >= 150 m).
world: campus
duration: 140
seed: 11
ci_variant: full
ci_variant_reason: >
  quick run (30 s, 160x120, seed 11, 2026-12-22) under the posyaw gauge: local ATE 1.43 % of the
  distance > 1.0 % (0.503 m; se3 0.179 m), ENU RMSE 1.107 m: 30 s leave 23 GNSS epochs after the
  init and the vertical error (#28) is not yet bounded by GNSS. Full run (140 s): 0.375 %, ENU
  0.371 m. CI gates the full run (~140 s).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  lookahead_m: 1.0
  waypoints:
    - {x: 48.0, y: 0.0, speed: 1.2}
    - {x: 48.0, y: 30.0, speed: 1.2}
    - {x: 0.0, y: 30.0, speed: 1.2}
    - {x: 0.0, y: 0.0, speed: 1.2}
    - {x: 3.0, y: 0.0, speed: 0.6, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15, depth_max_m: 10.0}
  imu: {rate_hz: 200}
  wheel: {rate_hz: 25}
  gnss: {enabled: true, rate_hz: 1, start_time: "2018-07-29 12:00:00", elevation_mask_deg: 10}
estimator:
  config: config/estimator.yaml
  # no_gnss: the same estimator with gnss.enable=false (the drift check's baseline).
  # window_coupling: the GNSS factors on the window poses (gnss.pose_coupling), for comparison;
  # its local ATE and ENU RMSE are in results.json (docs/gnss-checks.md, "Window coupling").
  baselines: [wheel_odometry, spp, spp_loose, no_gnss, window_coupling]
  # GNSS fusion (#8) on: anchor filter (estimator/gnss_fusion/anchor_filter.hpp), weights from
  # the receiver's reported std plus 0.3 m / sin(el) of model error, Huber 1.5.
  set: {gnss.enable: true, gnss.pr_sigma_m: 0.3, gnss.huber_pr: 1.5}
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/campus_opensky.yaml --seeds 10
# --jobs 2`, full size, 2026-12-22): passed 9 of 10; local ATE 0.478 ± 0.13 % of the distance,
# ENU RMSE 0.743 ± 0.30 m (seed 14: 1.437 m > 1.0 m), ENU below SPP and drift below no_gnss on 10
# of 10; ENU: mean + 3 std = 1.64 m is above the 1.0 m bound: the bound gates.
checks:
  regression:
    - {check: accuracy.ate_pct, max: 0.86, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
  # Measured full (seed 11, 2026-12-14): ENU RMSE 0.399 m (H 0.240, V 0.319) vs SPP 4.35 m and
  # spp_loose 1.73 m; local ATE 0.447 m (GNSS does not move the local poses).
  accuracy: {ate_pct_max: 1.0, enu_rmse_max: 1.0}
  # Issue #8: ENU RMSE below SPP's, and horizontal ENU drift lower than without GNSS: the
  # no_gnss local trajectory is placed in ENU by its first pose (truth position + yaw there, a
  # perfect start it could not have alone), both are graded by their horizontal RMSE over the
  # common span per metre travelled (docs/gnss-checks.md). Measured full (seed 11): 0.161 %
  # (0.240 m over 149 m) vs no_gnss 5.83 % (8.71 m: its yaw drifts ~13 deg in the first 20 s,
  # hidden by the SE3-aligned local ATE); quick: 1.52 % (0.43 m over 28 m) vs 1.65 % (0.46 m).
  gnss: {enu_must_beat: [spp], drift_must_beat: [no_gnss]}
# --quick (CI): 160x120 camera, first 30 s (34 m of the first side).
quick:
  duration: 30
  sensors:
    camera: {width: 160, height: 120}
  # 30 s leave 23 GNSS epochs after the init (7 s): the filter's own vertical 1-sigma is still
  # ~1.5 m there (full run: 0.4 m); measured quick ENU RMSE 0.99 m (SPP 4.40 m, spp_loose 2.58 m).
  checks:
    accuracy: {enu_rmse_max: 1.5}
