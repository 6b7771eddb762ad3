# Tree (Ground-Fusion "Tree" sequence): GNSS under tree canopy, issue #5. The route leaves the
# open lawn, drives 51 m along the tree avenue (crowns are NLOS material: attenuated, delayed
# signals; trunks block) and comes back over open ground.
name: tree
description: >
  Campus tree avenue: (-3,0) -> (-3,-20) -> east under 18 tree crowns to (48,-20) -> north to
  (48,0) -> back west to (0,0), 139 m at 1.0 m/s. Most satellites are NLOS under the crowns.
  Until GNSS fusion exists the check is the ATE of the local RGB-D + IMU + wheel estimate.
world: campus
duration: 150
seed: 12
robot: {x: -3, y: 0, yaw_deg: -90}
route:
  lookahead_m: 1.0
  waypoints:
    - {x: -3.0, y: -20.0, speed: 1.0}
    - {x: 48.0, y: -20.0, speed: 1.0}
    - {x: 48.0, y: 0.0, speed: 1.0}
    - {x: 0.0, y: 0.0, speed: 1.0, stop: 2}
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
# --quick (CI): 160x120 camera, first 45 s (into the avenue).
quick:
  duration: 45
  sensors:
    camera: {width: 160, height: 120}
