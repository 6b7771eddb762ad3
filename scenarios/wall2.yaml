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
  quick run (seed 6, 320x240, session 5): wheel_dynamic init at 0.53 s (bound 1.5 s met) and ATE 0.064 m (bound 0.12 m met), but wheel odometry alone gives 0.015 m on the straight textureless corridor (must_beat wheel_odometry kept: the paper's per-sequence baseline table is not in DESIGN.md, so whether the paper beat wheel odometry on Wall2 is not established here). Full run (640x480, 90 s) FAILS: the plain walls' image noise gives Shi-Tomasi corners (scores 6e-5..9e-5, half lost to flow-back each frame), so it initializes visual at 0.73 s, and pitch and accelerometer bias drift together (b_a -1.0 m/s^2, pitch -5 deg, z +1.5 m): ATE 1.82 m vs wheel odometry 0.28 m. Measured remedies, both off by default for their side effects: tracker.min_eigen 3e-4 (wheel_dynamic init, 0.38 m; starves motion-blurred views) and acc_bias_prior_sigma 0.1 (1.12 m; carpet-pull detection past its bound).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 20.0, y: 0.0, speed: 0.5}
    - {x: 20.0, y: 0.6, speed: 0.3}
    - {x: 0.5, y: 0.6, speed: 0.5, stop: 2}
estimator:
  baselines: [wheel_odometry, eskf]
checks:
  accuracy: {ate_rmse_max: 0.12, align: se3}
  init: {mode: wheel_dynamic, time_max_s: 1.5}
  baselines: {must_beat: [wheel_odometry]}
quick:
  duration: 20
  sensors: {camera: {width: 320, height: 240}}
