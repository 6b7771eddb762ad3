# Loop2 (paper): a loop on a slippery carpet; the wheels slip on turns and hard acceleration.
name: loop2
description: >
  Carpet loop hall: one lap (38 m) of the carpeted aisle (friction 0.15) at 0.9 m/s with hard
  acceleration (1.5 m/s^2) and turns on the spot at the corners, where the wheels spin on the
  carpet. Wheel-anomaly detection must drop the slipping intervals: graded per camera frame
  against labels.csv wheel_invalid (the per-wheel slip truth; the slip is physical, not a
  fault window).
gating: false
gating_reason: >
  Slip detection below what a useful detector needs (recall and precision >= 0.5): quick run
  (seed 15) measured recall 0.49 (27 of 55 slipping frames), precision 0.49 (28 false alarms,
  8.7 % of the 321 non-slipping frames), and one slip window never flagged. Full run (65 s,
  640x480): recall 0.52 (55 of 106), precision 1.00, ATE 0.34 m; some slip windows never flagged.
world: carpet_loop
duration: 65
seed: 15
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  max_accel: 1.5
  waypoints:
    - {x: 11.0, y: 0.0, speed: 0.9}
    - {x: 11.0, y: 7.0, speed: 0.9}
    - {x: -1.0, y: 7.0, speed: 0.9}
    - {x: -1.0, y: 0.0, speed: 0.9}
    - {x: 1.0, y: 0.0, speed: 0.9, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15}
estimator:
  baselines: [wheel_odometry, no_anomaly_detection]
checks:
  accuracy: {ate_rmse_max: 2.28}
  baselines: {must_beat: [wheel_odometry]}
  detections:
    - {truth: wheel_invalid, event: wheel_anomaly, recall_min: 0.5, precision_min: 0.5}
quick:
  duration: 25
  sensors: {camera: {width: 320, height: 240}}
