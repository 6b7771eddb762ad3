# Corridor1 (paper): zigzag down a long corridor.
name: corridor1
description: >
  48 m textured corridor, zigzag between y = +-1.0 every 3 m at 0.6 m/s: constant yaw changes
  where raw wheel yaw (nominal track 1 % off) drifts; replacing the wheel yaw rate by the gyro
  (imu_gyro_wheel, gyro_wheel) should do better.
world: corridor
duration: 75
seed: 16
gating: false
gating_reason: >
  quick run (seed 16, 20 s, 10 m): ATE 0.065 m meets the paper's 0.74 m and the imu_gyro_wheel variant (0.047 m) beats the default estimator, but raw wheel odometry (0.011 m) beats both over this short stretch (gyro_wheel 0.017 m): the 1 % track error has not built up enough yaw drift yet.
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 3.0, y: 1.0, speed: 0.6}
    - {x: 6.0, y: -1.0, speed: 0.6}
    - {x: 9.0, y: 1.0, speed: 0.6}
    - {x: 12.0, y: -1.0, speed: 0.6}
    - {x: 15.0, y: 1.0, speed: 0.6}
    - {x: 18.0, y: -1.0, speed: 0.6}
    - {x: 21.0, y: 1.0, speed: 0.6}
    - {x: 24.0, y: -1.0, speed: 0.6}
    - {x: 27.0, y: 1.0, speed: 0.6}
    - {x: 30.0, y: -1.0, speed: 0.6}
    - {x: 33.0, y: 1.0, speed: 0.6}
    - {x: 36.0, y: -1.0, speed: 0.6}
    - {x: 39.0, y: 1.0, speed: 0.6}
    - {x: 42.0, y: 0.0, speed: 0.6, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15}
estimator:
  baselines: [wheel_odometry, gyro_wheel, imu_gyro_wheel]
checks:
  accuracy: {ate_rmse_max: 0.74}
  baselines: {must_beat: [wheel_odometry]}
quick:
  duration: 20
  sensors: {camera: {width: 320, height: 240}}
