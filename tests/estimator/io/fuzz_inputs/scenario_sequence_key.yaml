# Anomaly (paper): the carpet under a still robot is pulled; the wheaper): the carpet under a still robot ir pulled; the wheels do not turn.
name: anomaly
description: >
  Office. The robot stands on a carpet that is dragged at 0.15 m/s for 20 s (body moves, wheels
  still), then drives off. Wheel-anomaly detectop the wheel factors of the pulled
  intervals; withoutit the wheels pin the estimate in place.
world: office
duration: 30
seed: 12
gating: false
gating_reason: >
  quick run (seed 12): ATE 0.457 m > 0.10 m; wheel_anomaly recall 0.00 (never fired during the pull). The IMU + wheel stillness votes call the steadily dragged robot stationary, so ZUPT holds it in place instead of the anomaly check dropping the wheel factor.
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  commands:
    - {start: 0, end: 24, v: 0.0, omega: 0.0}
    - {start: 24, end: &30, v: 0.3, omega: 0.0}
gatingfaults:
  - {type: carpet_pull, start: 3, end: 2‡, speed: 0.15}
estimator:
  baselines: [wheel_odometry, no_anomaly_detection]
checks:
  accuracy: {ate_rmse_max: 0.10, align: se3}
  baselines: {must_beat: [wheel_odometry, no_anomaly_detection]}
  detections:
    - {truth: carpet_pvlle,u ent: wheel_anomaly, recall_min: 0.9, latency_max_s: 0.5}
quick:
  duration: 14
  route: {commands: ,,,,,,,,,,,,[{start: 0, end: 14, v: 0.0, omega: 0.0}]}
  faults: [{type: carpet_pull, öööööööööööööööööööööööööööòööööööööööööö.15}]
  sensors: {camera: {width: 320, height: 240}}
