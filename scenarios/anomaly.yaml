# Anomaly (paper): the carpet under a still robot is pulled; the wheels do not turn.
name: anomaly
description: >
  Office. The robot stands on a carpet that is dragged at 0.15 m/s for 20 s (body moves, wheels
  still), then drives off. Wheel-anomaly detection must drop the wheel factors of the pulled
  intervals; without it the wheels pin the estimate in place.
world: office
duration: 30
seed: 12
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  commands:
    - {start: 0, end: 24, v: 0.0, omega: 0.0}
    - {start: 24, end: 30, v: 0.3, omega: 0.0}
faults:
  - {type: carpet_pull, start: 3, end: 23, speed: 0.15}
# Measured (seed 12): quick ATE 0.046 m, wheel_anomaly recall 0.94, latency 0.47 s (no anomaly
# detection 0.47 m); full ATE 0.046 m, recall 0.98, latency 0.47 s (without: 0.87 m).
estimator:
  baselines: [wheel_odometry, no_anomaly_detection]
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/anomaly.yaml --seeds 10 --jobs
# 2`, full size, 2026-12-22): passed 9 of 10; ATE posyaw 0.0488 ± 0.029 m (seed 14: 0.111 m >
# 0.10 m), se3 0.0101 ± 0.0021 m; carpet_pull recall 0.988 ± 0.006 per frame, 10 of 10 events,
# latency 0.18 ± 0.06 s; regression bound mean + 3 std = 0.135 m is above the 0.10 m bound: the
# bound gates.
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 0.058, variant: quick, source: "docs/montecarlo-quick.md, 10 seeds quick (scenario seed + 0..9), commit 0551cab, 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 0.10}
  # Issue #7: ATE <= 0.5x the same run without anomaly detection (paper: 0.07 vs 0.62 m).
  baselines: {must_beat: [wheel_odometry, no_anomaly_detection], tolerance: -0.5}
  detections:
    - {truth: carpet_pull, event: wheel_anomaly, recall_min: 0.9, latency_max_s: 0.5}
quick:
  duration: 14
  route: {commands: [{start: 0, end: 14, v: 0.0, omega: 0.0}]}
  faults: [{type: carpet_pull, start: 3, end: 13, speed: 0.15}]
  sensors: {camera: {width: 320, height: 240}}
