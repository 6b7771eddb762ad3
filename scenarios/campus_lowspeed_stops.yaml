# Campus low speed with long stops (GNSS, issue #8): the case the low-speed gate is for. The
# receiver has code multipath (sensors.gnss.multipath_sigma0_m): per satellite an error that
# decorrelates within ~0.5 m of antenna travel, so while the robot crawls or stands it is nearly
# the same error epoch after epoch, which a fusion that takes every epoch as independent
# accumulates. The estimator runs the window-coupled GNSS factors (gnss.pose_coupling, GVINS
# style: pseudoranges and Dopplers on the window's poses), where GNSS moves the local poses, so
# the check is the issue's: local ATE with the gate lower than without it (baseline
# no_lowspeed_gating = the same estimator with gnss.use_lowspeed_gate=false).
# campus_lowspeed (4 s stops, white noise, default anchor filter) is the case where the gate
# costs; both are reported (docs/gnss-checks.md, "Low-speed gate").
name: campus_lowspeed_stops
description: >
  Open campus lawn: (0,0) -> (15,0) at 1.0 m/s -> (18,0) at 0.15 m/s, 20 s stop -> (30,0) at
  1.0 m/s -> (30,3) at 0.2 m/s, 20 s stop -> (30,15) at 1.0 m/s. GNSS at 1 Hz with code
  multipath 0.4 m at zenith, window-coupled fusion.
world: campus
duration: 90
seed: 14
gating: false
gating_reason: >
  Monte-Carlo at full size (docs/montecarlo.md, 10 seeds 14..23, posyaw gauge, 2026-12-22):
  passed 6 of 10; local ATE 0.280 ± 0.13 m, below the same estimator without the low-speed gate
  on 6 of 10 seeds (seeds 16, 17, 18, 23 lose); 100 % of slow epochs gated, 1.4 ± 2.3 % of fast
  ones on every seed. The gate's benefit to the local accuracy is not robust over seeds (issue
  #29).
ci_variant: full
ci_variant_reason: >
  quick run (60 s, 160x120, seed 14, 2026-12-22) under the posyaw gauge: local ATE 0.373 m vs
  0.303 m without the low-speed gate, beats.no_lowspeed_gating fails (se3: 0.266 vs 0.348 m);
  60 s hold one crawl and one stop, too little for the gate's effect to outweigh the vertical
  error (#28). Full run (90 s): 0.159 m vs 0.364 m. CI gates the full run (~60 s).
# Measured (2026-12-21, scenario seeds 14 / 21 / 22 / 23), local ATE gate on / off:
# full 0.126/0.243, 0.125/0.143, 0.154/0.217, 0.161/0.139 m; quick 0.266/0.348, 0.142/0.197,
# 0.148/0.219, 0.221/0.217 m. The gate wins on 3 of 4 seeds; on seed 23 it loses (full 16 %,
# quick 2 %). The ENU RMSE goes the other way (fewer GNSS epochs): full 4.49/3.66,
# 1.55/1.19, 1.53/1.54, 0.68/0.51 m, not checked here (campus_opensky checks ENU).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  lookahead_m: 1.0
  waypoints:
    - {x: 15.0, y: 0.0, speed: 1.0}
    - {x: 18.0, y: 0.0, speed: 0.15, stop: 20}
    - {x: 30.0, y: 0.0, speed: 1.0}
    - {x: 30.0, y: 3.0, speed: 0.2, stop: 20}
    - {x: 30.0, y: 15.0, speed: 1.0}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15, depth_max_m: 10.0}
  imu: {rate_hz: 200}
  wheel: {rate_hz: 25}
  gnss: {enabled: true, rate_hz: 1, start_time: "2018-07-29 12:00:00", elevation_mask_deg: 10,
         multipath_sigma0_m: 0.4}
estimator:
  config: config/estimator.yaml
  baselines: [wheel_odometry, spp_loose, no_lowspeed_gating]
  set: {gnss.enable: true, gnss.pose_coupling: true, gnss.pr_sigma_m: 0.3, gnss.huber_pr: 1.5}
checks:
  accuracy: {ate_rmse_max: 0.63}
  baselines: {must_beat: [no_lowspeed_gating]}
  gnss: {lowspeed_gated_min: 0.95, fast_gated_max: 0.05}
# --quick (CI): 160x120 camera, first 60 s (the first crawl and 20 s stop, and the fast part after).
quick:
  duration: 60
  sensors:
    camera: {width: 160, height: 120}
