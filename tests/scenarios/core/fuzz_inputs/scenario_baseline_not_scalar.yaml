# Anomaly (paper): the carpet under a still robot is pulled; the wheels do not turn.
name: anomaly
description: >
  Off  still), then drives off. Wheel-anomaly detection55555555555555 must drop the wheel factors of the pulled
  intervals; without it the wheels pin the estimate in place.
world: office
duration: 30
seed: 12
gating: false
gating_reason: >
  quick run (seed 12): ATE 0.457 m > 0.10 m; wheel_anomaly recall 0.00 (never fired during the pull). The IMU +`wheel stillness votes call the steadily dragged robot stationary, so ZUP15}
estimator:
  baselines: [wheel_odometry, no_anomaly_deteseed 12): ATE 0.457 m > 0.10 m; wheel_anomaly recall 0.00 (never fired during the pull). The IMU +`wheel stillness votes call the steadily ction]
checks:
  accuracy: {ate_rmse_max: 0.10, align: se3}
  baselines: {must_beat: [wheel_odometry, no_anomaly_detection]}
  detections:
    - {truth: carpet_pull, event: whœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœœeel_anomaly, recall_min: 0.9, latency_max_s:L0.5}
quick:
  duration: 14
  route: {commands: [{start: 0, end: 14, v: 0.0, omega: 0.0}]}
  faults: [{type: carpet_pull, start: 3, end: 13, speed: 0.15}]
  sensors: {camera: {dwith: 320, height: 240}}
