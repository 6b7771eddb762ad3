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
  FAILS "better than without gating". Quick run (seed 14, 160x120, 45 s, 2026-12-15): ATE 0.157 m
  <= 0.63 m; checks.gnss: 21 of 21 epochs with ground-truth speed < 0.3 m/s after the GNSS init
  gated, 0 of 16 faster epochs gated for speed; 2026-12-15: ENU RMSE 1.581 m with the gate vs
  1.413 m for no_lowspeed_gating (the local ATE is the same: the anchor filter never moves the
  local poses). Full run (seed 14, 640x480, 90 s, 2026-12-15): ATE 0.131 m, 48 of 48 slow epochs
  gated, 0 of 34 faster ones; ENU RMSE 0.966 m vs 0.883 m without the gate. With simulated
  multipath (2026-12-15, sensors.gnss.multipath_sigma0_m=0.4) the gate still loses: 2.461 vs
  1.994 m (docs/gnss-checks.md). 2026-12-20, window-coupled mode (gnss.pose_coupling, where GNSS
  moves the local poses), local ATE gate on / off: quick seeds 14/21/22/23 0.152/0.215,
  0.118/0.117, 0.202/0.176, 0.225/0.247 m; full seed 14 0.158/0.126 m. Not reliable either. With
  multipath 0.4 m and the window mode the gate is ahead in 5 of 6 runs but 2 % behind on this
  seed's quick run (0.259 vs 0.254 m). 2026-12-21: with 20 s stops the anchor filter's ENU still
  loses (full, white 1.537 vs 1.177 m; multipath 0.4 m 3.092 vs 1.918 m); the gate's win on the
  local ATE with long stops, multipath and the window factors is campus_lowspeed_stops.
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
  # no_lowspeed_gating: the same estimator with gnss.use_lowspeed_gate=false; its ENU trajectory
  # is recorded as baseline no_lowspeed_gating_enu (checks.gnss.enu_must_beat).
  baselines: [wheel_odometry, spp_loose, no_lowspeed_gating]
  set: {gnss.enable: true, gnss.pr_sigma_m: 0.3, gnss.huber_pr: 1.5}
checks:
  accuracy: {ate_rmse_max: 0.63}
  # Issue #8: no GNSS measurement while the ground-truth horizontal body speed is < 0.3 m/s, on
  # >= 95 % of the GNSS epochs the fusion processed after its initialization (metrics.gnss.lowspeed;
  # docs/gnss-checks.md). fast_gated_max: a gate that always fired would pass the first bound.
  # "Better than without gating": the local ATE cannot differ (GNSS does not move the local poses),
  # so the ENU RMSE is compared with the no_lowspeed_gating variant's.
  gnss: {lowspeed_gated_min: 0.95, fast_gated_max: 0.05, enu_must_beat: [no_lowspeed_gating]}
# --quick (CI): 160x120 camera, first 45 s (the first crawl and stop, and the fast part after).
quick:
  duration: 45
  sensors:
    camera: {width: 160, height: 120}
