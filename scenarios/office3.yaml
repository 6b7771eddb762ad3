# Office3 (Ground-Fusion paper): textured office loop, rich features. Default scenario.
name: office3
description: >
  Textured office, ~26 m loop at 0.5 m/s. Visual initialization while moving; the full
  RGB-D + IMU + wheel estimator must beat wheel dead-reckoning and the paper's 0.14 m.
world: office
duration: 60
seed: 3
ci_variant: full
ci_variant_reason: >
  quick run (20 s, 320x240) on 10 seeds (docs/montecarlo-quick.md, commit 0551cab, 2026-12-22)
  passes on 4: ATE posyaw 0.0375 +- 0.015 m; beats.wheel_odometry holds on 4 (the wheel baseline
  is 0.0327 m on every seed: the sim's wheels have no per-seed noise or calibration draw, issue
  'Sensor realism'), ate_pct on 6. The full run passes on 10 of 10 (docs/montecarlo.md).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  lookahead_m: 0.6
  waypoints:
    - {x: 3.0, y: 0.0, speed: 0.5}
    - {x: 3.0, y: 2.0, speed: 0.5}
    - {x: -3.0, y: 2.0, speed: 0.5}
    - {x: -3.0, y: -2.0, speed: 0.5}
    - {x: 3.0, y: -2.0, speed: 0.5}
    - {x: 3.0, y: 0.0, speed: 0.5}
    - {x: 0.5, y: 0.0, speed: 0.5, stop: 3}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15}
  imu: {rate_hz: 200}
  wheel: {rate_hz: 25}
estimator:
  config: config/estimator.yaml
  baselines: [wheel_odometry, gyro_wheel, eskf, vio_no_wheel]
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/office3.yaml --seeds 10 --jobs
# 2`, full size, 2026-12-22): passed 10 of 10; ATE posyaw 0.0219 ± 0.0083 m, 0.088 ± 0.033 % of
# the distance (the 0.10 m / 0.5 % bounds are below the paper's real-data 0.14 m; the sim is far
# kinder (exact calibration, no lens distortion: issue 'Sensor realism'), so the regression
# bounds below gate); wheel-anomaly false alarms 0.0024 ± 0.0020 of the frames (0.02: issue #7's tolerance);
# init 0.467 s.
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 0.047, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
    - {check: accuracy.ate_pct, max: 0.19, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 0.10, ate_pct_max: 0.5}
  init: {mode: visual, time_max_s: 1.5}
  baselines: {must_beat: [wheel_odometry, vio_no_wheel]}
  # #7: wheel-anomaly false alarms on a normal drive (no fault: every frame is outside faults)
  detections:
    - {truth: wheel_invalid, event: wheel_anomaly, false_alarm_max: 0.02}
# --quick (CI): 320x240 camera, first 20 s of the route; same bounds.
quick:
  duration: 20
  sensors:
    camera: {width: 320, height: 240}
