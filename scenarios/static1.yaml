# Static1 (paper): robot standing still with its wheels off the ground and spinning.
name: static1
description: >
  Office. The chassis is held off the ground (suspension) for the whole run while the wheels
  are driven at 0.4 m/s: wheel odometry says "moving", the body is still. Stationary
  initialization, ZUPT and wheel-anomaly handling must keep the estimate in place.
world: office
duration: 30
seed: 11
gating: true
gating_reason: >
  quick run (seed 11, gauge_hold always + gauge_hold_prior, the default since #7's prior move e76a601): stationary init at 0.6 s (<= 1.0 s), stationary recall 0.939, ATE 0.0020 m <= 0.01 m: passes. Full run (30 s): stationary init at 0.667 s, recall 0.978, ATE 0.0036 m: passes, gating. gauge_hold off: 0.011 m (gauge drift of the window after the first parked keyframe is marginalized).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  commands:                    # lifted at t = 0; the wheels start spinning at 1.5 s
    - {start: 0, end: 1.5, v: 0.0, omega: 0.0}
    - {start: 1.5, end: 30, v: 0.4, omega: 0.0}
faults:
  - {type: suspension, start: 0, end: 30}
estimator:
  baselines: [wheel_odometry, no_zupt]
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/static1.yaml --seeds 10 --jobs
# 2`, full size, 2026-12-22): passed 10 of 10; ATE posyaw 0.00316 ± 0.00072 m; stationary recall
# 1.000; init 0.667 s on every seed.
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 0.0053, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
    - {check: accuracy.ate_rmse_m, max: 0.0049, variant: quick, source: "docs/montecarlo-quick.md, 10 seeds quick (scenario seed + 0..9), commit 0551cab, 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 0.01}
  init: {mode: stationary, time_max_s: 1.0}
  baselines: {must_beat: [wheel_odometry]}
  detections:
    - {truth: stationary, event: stationary, recall_min: 0.9}
quick:
  duration: 10
  route: {commands: [{start: 0, end: 1.5, v: 0.0, omega: 0.0}, {start: 1.5, end: 10, v: 0.4, omega: 0.0}]}
  faults: [{type: suspension, start: 0, end: 10}]
  sensors: {camera: {width: 320, height: 240}}
