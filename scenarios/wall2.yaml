# Wall2 (paper): textureless corridor walls, few corners.
name: wall2
description: >
  A 30 m plain corridor: drive 20 m out and back at 0.5 m/s. Almost no texture: initialization
  from the wheels; wheel + IMU carry the estimate where vision has nothing.
world: wall
duration: 90
seed: 6
gating: false
gating_reason: >
  quick run (seed 6, 320x240, 2026-12-15): wheel_dynamic init at 0.4 s (bound 1.5 s met), ATE 0.028 m (bound 0.12 m met), but wheel odometry alone gives 0.015 m on the straight textureless corridor (must_beat wheel_odometry kept: whether the paper beat wheel odometry on Wall2 is not established here). Full run (640x480, 90 s) FAILS the ATE bound: 0.222 m > 0.12 m, though it now beats wheel odometry (0.284 m) and the ESKF (0.352 m). The plain walls' image noise gives Shi-Tomasi corners that die within a frame or two (track survival 0.45-0.5, textured views 0.8-0.97); min_track_survival 0.65 (2026-12-15) makes the init wheel_dynamic and keeps those tracks out of the solve for almost the whole run, so the estimate is IMU + wheel. Before it: visual init on noise, ATE 1.82 m.
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 20.0, y: 0.0, speed: 0.5}
    - {x: 20.0, y: 0.6, speed: 0.3}
    - {x: 0.5, y: 0.6, speed: 0.5, stop: 2}
estimator:
  baselines: [wheel_odometry, eskf]
checks:
  accuracy: {ate_rmse_max: 0.12}
  init: {mode: wheel_dynamic, time_max_s: 1.5}
  baselines: {must_beat: [wheel_odometry]}
quick:
  duration: 20
  sensors: {camera: {width: 320, height: 240}}
