# Rotation3 (paper): pure rotation in place (no translation to triangulate from).
name: rotation3
description: >
  Office. The robot turns on the spot at 0.6 rad/s, both ways, with short pauses.
world: office
duration: 40
seed: 8
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  commands:
    - {start: 0, end: 2, v: 0.0, omega: 0.0}
    - {start: 2, end: 18, v: 0.0, omega: 0.6}
    - {start: 18, end: 20, v: 0.0, omega: 0.0}
    - {start: 20, end: 38, v: 0.0, omega: -0.6}
    - {start: 38, end: 40, v: 0.0, omega: 0.0}
estimator:
  baselines: [wheel_odometry, gyro_wheel]
# The paper's check is the ATE bound alone: in pure rotation, wheel odometry's position is
# exact by construction (quick run: 3e-5 m), so "beats wheel odometry" says nothing here.
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/rotation3.yaml --seeds 10 --jobs
# 2`, full size, 2026-12-22): passed 10 of 10; ATE posyaw 0.00252 ± 0.00036 m (the 0.08 m bound
# is the paper's real-data figure; the sim is far kinder (exact calibration, no lens distortion:
# issue 'Sensor realism'), so the regression bound below gates).
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 0.0036, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
    - {check: accuracy.ate_rmse_m, max: 0.0072, variant: quick, source: "docs/montecarlo-quick.md, 10 seeds quick (scenario seed + 0..9), commit 0551cab, 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 0.08}
quick:
  duration: 12
  route:
    commands:
      - {start: 0, end: 2, v: 0.0, omega: 0.0}
      - {start: 2, end: 7, v: 0.0, omega: 0.6}
      - {start: 7, end: 12, v: 0.0, omega: -0.6}
  sensors: {camera: {width: 320, height: 240}}
