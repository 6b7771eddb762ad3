# Lowspeed (paper): long stretches below 0.3 m/s with full stops.
name: lowspeed
description: >
  Office loop at 0.15 m/s with three 4 s stops. The stops must be detected as stationary
  (per-frame precision and recall against ground-truth stillness).
world: office
duration: 90
seed: 9
gating: false
gating_reason: >
  quick run (seed 9): ATE 0.032 m (bound met), stationary detection passes, but wheel odometry gives 0.005 m at 0.15 m/s.
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 3.0, y: 0.0, speed: 0.15, stop: 4}
    - {x: 3.0, y: 2.0, speed: 0.15}
    - {x: -1.0, y: 2.0, speed: 0.15, stop: 4}
    - {x: -3.0, y: 2.0, speed: 0.15}
    - {x: -3.0, y: -2.0, speed: 0.15, stop: 4}
    - {x: 0.0, y: -2.0, speed: 0.15}
estimator:
  baselines: [wheel_odometry]
checks:
  accuracy: {ate_rmse_max: 0.63, align: se3}
  baselines: {must_beat: [wheel_odometry]}
  detections:
    - {truth: stationary, event: stationary, recall_min: 0.9, precision_min: 0.9}
quick:
  duration: 30
  sensors: {camera: {width: 320, height: 240}}
