# Occlusion4 (paper): camera fully occluded for the first 8 s while driving.
name: occlusion4
description: >
  Office loop at 0.5 m/s with the lens covered for the first 8 s: initialization must come from
  the wheels (wheel-dynamic) and visual factors must rejoin when the view clears.
world: office
duration: 60
seed: 4
gating: false
gating_reason: >
  quick run (seed 4): wheel_dynamic init only at 3.0 s (visual-init timeout; bound 1.5 s) and ATE 0.42 m > 0.15 m (ESKF 0.022 m): the wheel-dynamic initial state is not accurate enough yet.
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
  - {type: occlusion, start: 0, end: 8, fraction: 1.0}
estimator:
  baselines: [wheel_odometry, eskf]
checks:
  accuracy: {ate_rmse_max: 0.15, align: se3}
  init: {mode: wheel_dynamic, time_max_s: 1.5}
  baselines: {must_beat: [eskf]}
quick:
  duration: 20
  sensors: {camera: {width: 320, height: 240}}
