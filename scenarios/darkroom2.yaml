# Darkroom2 (paper): near darkness for the whole run.
name: darkroom2
description: >
  Office loop at 0.5 m/s with the lights dimmed to 3 % (the camera's auto-gain makes the images
  dark and noisy): few features, wheel-dynamic initialization.
world: office
duration: 60
seed: 5
gating: false
gating_reason: >
  quick run (seed 5, commit eb7271a): wheel_dynamic init at 0.4 s now (reason dark_images: mean gray level 13.8 < 30), ATE 0.068 m (bound 0.22 met) but wheel odometry 0.033 m is better (was visual init, 0.057 m).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 3.0, y: 0.0, speed: 0.5}
    - {x: 3.0, y: 2.0, speed: 0.5}
    - {x: -3.0, y: 2.0, speed: 0.5}
    - {x: -3.0, y: -2.0, speed: 0.5}
    - {x: 3.0, y: -2.0, speed: 0.5}
    - {x: 3.0, y: 0.0, speed: 0.5}
    - {x: 0.5, y: 0.0, speed: 0.5, stop: 3}
faults:
  - {type: darkness, start: 0, end: 60, gain: 0.03}
estimator:
  baselines: [wheel_odometry, eskf]
checks:
  accuracy: {ate_rmse_max: 0.22}
  init: {mode: wheel_dynamic, time_max_s: 1.5}
  baselines: {must_beat: [wheel_odometry]}
quick:
  duration: 20
  faults: [{type: darkness, start: 0, end: 20, gain: 0.03}]
  sensors: {camera: {width: 320, height: 240}}
