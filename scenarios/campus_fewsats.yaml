# Few satellites (issue #8): the campus open-sky loop with only the 3 strongest satellites kept
# for 30 s (sim fault gnss_few_sats). Tight coupling must still use them: the horizontal error
# must grow slower over those 30 s than with GNSS off.
name: campus_fewsats
description: >
  Outdoor campus, 156 m rectangle loop at 1.2 m/s under open sky; GNSS at 1 Hz, but from 20 to
  50 s the receiver reports only its 3 strongest satellites (no standalone fix). Checks: local
  ATE, and the horizontal ENU error growth over 20-50 s of the GNSS fusion against the same
  estimator without GNSS placed by the truth at 20 s.
world: campus
duration: 140
seed: 17
gating: false
gating_reason: >
  2026-12-22, seed 17, posyaw gauge: quick run (55 s, 160x120): horizontal ENU error growth over
  20-50 s 0.814 m (placed at the window start like no_gnss) vs no_gnss 2.113 m passes, local ATE
  1.658 % > 1 % fails. Full run (140 s, 640x480): growth 0.258 m vs 0.342 m, local ATE 0.333 %:
  passes. gnss_degraded at 20.53 s (3 satellites), gnss_recovered at 50.07 s. Not yet measured
  over seeds.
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
faults:
  - {type: gnss_few_sats, start: 20, end: 50, count: 3}
estimator:
  config: config/estimator.yaml
  baselines: [wheel_odometry, spp, no_gnss]
  set: {gnss.enable: true, gnss.pr_sigma_m: 0.3, gnss.huber_pr: 1.5}
checks:
  accuracy: {ate_pct_max: 1.0}
  gnss: {growth_window_s: [20, 50], growth_must_beat: [no_gnss]}
# --quick: 160x120 camera, first 55 s (through the few-satellite window).
quick:
  duration: 55
  sensors:
    camera: {width: 160, height: 120}
