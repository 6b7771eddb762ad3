# Roughroad3 (paper): a bumpy road shakes the robot (IMU vibration, wheel hops, camera shake).
name: roughroad3
description: >
  Rough road between textured walls: rounded ridges (8-25 mm) across the road every 0.5-1.3 m,
  yawed so the wheels hit them one after the other, plus pebbles. Straight out at 0.5 m/s, a
  turn on the spot, part of the way back.
world: rough
duration: 50
seed: 13
gating: false
gating_reason: >
  quick run (seed 13): ATE 0.071-0.082 m (two estimator builds) meets the paper's 0.11 m, but wheel odometry (0.042 m) beats the estimator on the straight bumpy road: the sphere wheels roll over the sim's ridges without slip, so the bumps disturb the wheels less than the IMU/camera (roll/pitch rate rms 0.26 rad/s).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 18.0, y: 0.0, speed: 0.5}
    - {x: 18.0, y: 0.8, speed: 0.3}
    - {x: 6.0, y: 0.8, speed: 0.5, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15}
estimator:
  baselines: [wheel_odometry, eskf]
checks:
  accuracy: {ate_rmse_max: 0.11, align: se3}
  baselines: {must_beat: [wheel_odometry]}
quick:
  duration: 16
  route: {waypoints: [{x: 7.0, y: 0.0, speed: 0.5, stop: 1}]}
  sensors: {camera: {width: 320, height: 240}}
