# Campus low speed (GNSS, issue #8): the paper's Lowspeed idea outdoors, where GNSS exists. Fast
# stretches (1.0 m/s) for the GNSS initialization alternate with crawling (0.15-0.2 m/s) and
# full stops; below 0.3 m/s the Doppler is at its noise level, so no GNSS measurement may be used
# (gnss_epoch events with gated = lowspeed, gnss_lowspeed_start/end).
name: campus_lowspeed
description: >
  Open campus lawn: (0,0) -> (15,0) at 1.0 m/s -> (18,0) at 0.15 m/s, 4 s stop -> (30,0) at
  1.0 m/s -> (30,3) at 0.2 m/s, 4 s stop -> (30,15) at 1.0 m/s. GNSS at 1 Hz, fusion on.
world: campus
duration: 90
seed: 14
gating: false
gating_reason: >
  new scenario (#8): quick run (seed 14, 160x120, 45 s) passes with ATE 0.611 m <= 0.63 m, within
  3 % of the bound (the local estimate at 0.15-0.2 m/s; wheel odometry 0.033 m); GNSS low-speed
  gating: 22 of 22 epochs with ground-truth speed < 0.3 m/s gated (21 lowspeed, 1 before the
  init), 0 of 23 faster epochs gated for speed. Full run not measured yet.
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  lookahead_m: 1.0
  waypoints:
    - {x: 15.0, y: 0.0, speed: 1.0}
    - {x: 18.0, y: 0.0, speed: 0.15, stop: 4}
    - {x: 30.0, y: 0.0, speed: 1.0}
    - {x: 30.0, y: 3.0, speed: 0.2, stop: 4}
    - {x: 30.0, y: 15.0, speed: 1.0}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15, depth_max_m: 10.0}
  imu: {rate_hz: 200}
  wheel: {rate_hz: 25}
  gnss: {enabled: true, rate_hz: 1, start_time: "2018-07-29 12:00:00", elevation_mask_deg: 10}
estimator:
  config: config/estimator.yaml
  baselines: [wheel_odometry, spp_loose]
  set: {gnss.enable: true, gnss.pr_sigma_m: 0.3, gnss.huber_pr: 1.5}
checks:
  accuracy: {ate_rmse_max: 0.63, align: se3}
  # Issue #8: no GNSS measurement while the ground-truth horizontal body speed is < 0.3 m/s, on
  # >= 95 % of the GNSS epochs the fusion processed after its initialization (metrics.gnss.lowspeed;
  # docs/gnss-checks.md).
  gnss: {lowspeed_gated_min: 0.95}
# --quick (CI): 160x120 camera, first 45 s (the first crawl and stop, and the fast part after).
quick:
  duration: 45
  sensors:
    camera: {width: 160, height: 120}
