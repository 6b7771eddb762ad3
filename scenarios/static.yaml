# Static (paper): suspended robot with its wheels driven; odometry says it moves.
name: static
description: >
  Office. The chassis is held off the ground (suspension) for the whole run while the wheels
  are driven at 0.5 m/s from t = 0.3 s: wheel odometry reports ~0.5 m/s, the body is still.
  The wheel-anomaly detection must flag (almost) every frame and the estimate must stay put
  (paper: 0.01 m with detection, 2.35 m without).
world: office
duration: 30
seed: 17
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  commands:
    - {start: 0, end: 0.3, v: 0.0, omega: 0.0}
    - {start: 0.3, end: 30, v: 0.5, omega: 0.0}
faults:
  - {type: suspension, start: 0, end: 30}
estimator:
  baselines: [wheel_odometry, no_anomaly_detection]
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/static.yaml --seeds 10 --jobs
# 2`, full size, 2026-12-22): passed 10 of 10; ATE posyaw 0.00408 ± 0.00054 m; suspension recall
# 1.000 per frame, 10 of 10 events.
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 0.0057, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
    - {check: accuracy.ate_rmse_m, max: 0.0059, variant: quick, source: "docs/montecarlo-quick.md, 10 seeds quick (scenario seed + 0..9), commit 0551cab, 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 0.01}
  # Issue #7: without anomaly handling (no_anomaly_detection: neither the anomaly check nor the
  # ZUPT's turning-wheel rule drops a wheel factor) >= 5x worse, i.e. ATE <= 0.2x the baseline's.
  # Seed 17, 2026-12-15: quick 0.0032 m vs 1.116 m, full 0.0049 m vs 1.912 m (paper: 0.01 vs 2.35).
  baselines: {must_beat: [wheel_odometry, no_anomaly_detection], tolerance: -0.8}
  detections:
    - {truth: suspension, event: wheel_anomaly, recall_min: 0.9}
quick:
  duration: 10
  route: {commands: [{start: 0, end: 0.3, v: 0.0, omega: 0.0}, {start: 0.3, end: 10, v: 0.5, omega: 0.0}]}
  faults: [{type: suspension, start: 0, end: 10}]
  sensors: {camera: {width: 320, height: 240}}
