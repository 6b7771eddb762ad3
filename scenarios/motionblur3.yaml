# Motionblur3 (paper): aggressive turns with exposure blur.
name: motionblur3
description: >
  Office. Fast zig-zag turns (±1.5 rad/s) while driving at 0.4 m/s, images rendered with a
  30 ms exposure averaged over the true motion: blurred frames, wheel-dynamic initialization.
world: office
duration: 20
seed: 10
gating: true
gating_reason: >
  quick run (seed 10, commit eb7271a): wheel_dynamic init at 0.467 s (aggressive: trailing 0.2 s median |gyro| > 1 rad/s during the spin-up), ATE 0.015 m meets 0.26 m and beats the ESKF (0.435 m). Full run (20 s): wheel_dynamic at 0.467 s, ATE 0.014 m, ESKF 1.765 m: passes, gating.
robot: {x: 0, y: -0.5, yaw_deg: 0}   # zig-zags drift ~1.5 m to +y: clear of the columns (groundfusion check)
route:
  commands:
    - {start: 0, end: 2, v: 0.4, omega: 1.5}
    - {start: 2, end: 4, v: 0.4, omega: -1.5}
    - {start: 4, end: 6, v: 0.4, omega: 1.5}
    - {start: 6, end: 8, v: 0.4, omega: -1.5}
    - {start: 8, end: 10, v: 0.4, omega: 1.5}
    - {start: 10, end: 12, v: 0.4, omega: -1.5}
    - {start: 12, end: 14, v: 0.4, omega: 1.5}
    - {start: 14, end: 16, v: 0.4, omega: -1.5}
    - {start: 16, end: 20, v: 0.0, omega: 0.0}
faults:
  - {type: motion_blur, start: 0, end: 20, exposure_s: 0.03}
estimator:
  baselines: [wheel_odometry, eskf]
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/motionblur3.yaml --seeds 10
# --jobs 2`, full size, 2026-12-22): passed 10 of 10; ATE posyaw 0.0162 ± 0.0026 m (the 0.26 m
# bound is the paper's real-data figure; the sim is far kinder (exact calibration, no lens
# distortion: issue 'Sensor realism'), so the regression bound below gates); init 0.467 s on
# every seed (the 1.5 s bound: the paper's 1.30 s on real data, rounded up).
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 0.025, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
    - {check: accuracy.ate_rmse_m, max: 0.012, variant: quick, source: "docs/montecarlo-quick.md, 10 seeds quick (scenario seed + 0..9), commit 0551cab, 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 0.26}
  init: {mode: wheel_dynamic, time_max_s: 1.5}
  baselines: {must_beat: [eskf]}
quick:
  duration: 8
  route:
    commands:
      - {start: 0, end: 2, v: 0.4, omega: 1.5}
      - {start: 2, end: 4, v: 0.4, omega: -1.5}
      - {start: 4, end: 6, v: 0.4, omega: 1.5}
      - {start: 6, end: 8, v: 0.0, omega: 0.0}
  faults: [{type: motion_blur, start: 0, end: 8, exposure_s: 0.03}]
  sensors: {camera: {width: 320, height: 240}}
