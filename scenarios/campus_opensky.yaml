# Campus open sky (GNSS, issue #5): a 150 m loop on the open lawn of the campus world with the
# simulated GNSS receiver on real broadcast ephemerides (ELKO, 2018-07-29).
name: campus_opensky
description: >
  Outdoor campus, 156 m rectangle loop at 1.2 m/s under open sky (buildings >= 25 m away).
  GNSS at 1 Hz (GPS + Galileo + BeiDou, real broadcast orbits shifted to the scenario epoch).
  Until GNSS fusion exists the check is the ATE of the local RGB-D + IMU + wheel estimate.
world: campus
duration: 140
seed: 11
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  lookahead_m: 1.0
  waypoints:
    - {x: 48.0, y: 0.0, speed: 1.2}
    - {x: 48.0, y: 30.0, speed: 1.2}
    - {x: 0.0, y: 30.0, speed: 1.2}
    - {x: 0.0, y: 0.0, speed: 1.2}
    - {x: 3.0, y: 0.0, speed: 0.6, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15, depth_max_m: 10.0}
  imu: {rate_hz: 200}
  wheel: {rate_hz: 25}
  gnss: {enabled: true, rate_hz: 1, start_time: "2018-07-29 12:00:00", elevation_mask_deg: 10}
estimator:
  config: config/estimator.yaml
  baselines: [wheel_odometry]
checks:
  accuracy: {ate_pct_max: 1.0, align: se3}
# --quick (CI): 160x120 camera, first 30 s (34 m of the first side).
quick:
  duration: 30
  sensors:
    camera: {width: 160, height: 120}
