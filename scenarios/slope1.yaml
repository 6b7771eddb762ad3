# Slope1 (paper): up a ramp and down again.
name: slope1
description: >
  Slope hall: 12 deg ramp up (rise 1.06 m), 4 m plateau, 12 deg ramp down, flat floor, driven
  straight along x at 0.5 m/s. The planar-motion assumption breaks on the ramps; gravity
  changes direction in the body frame.
world: slope
duration: 48
seed: 14
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 22.0, y: 0.0, speed: 0.5, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15}
estimator:
  baselines: [wheel_odometry, eskf]
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/slope1.yaml --seeds 10 --jobs
# 2`, full size, 2026-12-22): passed 10 of 10; ATE posyaw 0.047 ± 0.020 m (the 0.64 m bound is
# the paper's real-data figure; the sim is far kinder (exact calibration, no lens distortion:
# issue 'Sensor realism'), so the regression bound below gates).
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 0.11, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
    - {check: accuracy.ate_rmse_m, max: 0.12, variant: quick, source: "docs/montecarlo-quick.md, 10 seeds quick (scenario seed + 0..9), commit 0551cab, 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 0.64}
  baselines: {must_beat: [wheel_odometry]}
quick:
  duration: 30
  route: {waypoints: [{x: 16.0, y: 0.0, speed: 0.6}]}
  sensors: {camera: {width: 320, height: 240}}
