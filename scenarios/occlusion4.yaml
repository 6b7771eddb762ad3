# Occlusion4 (paper): camera fully occluded for the first 8 s while driving.
name: occlusion4
description: >
  Office loop at 0.5 m/s with the lens covered for the first 8 s: initialization must come from
  the wheels (wheel-dynamic) and visual factors must rejoin when the view clears.
world: office
duration: 60
seed: 4
ci_variant: full
ci_variant_reason: >
  quick run (20 s, 320x240, seed 4, 2026-12-22) under the posyaw gauge: ATE 0.0297 m vs the
  ESKF's 0.0283 m, beats.eskf fails by 5 % (se3 hid it: 0.0206 vs 0.0219 m); over 20 s the ESKF
  has not drifted yet and the estimator's vertical error (#28) decides. The full run is the
  scenario: 0.0267 m vs 0.130 m. CI gates the full run (~35 s).
gating: true
gating_reason: >
  quick run (seed 4, gauge_hold always + gauge_hold_prior, the default since #7's prior move e76a601): wheel_dynamic init at 0.4 s, ATE 0.0208 m <= 0.15 m, beats the ESKF (0.0219 m): passes. Full run (60 s): ATE 0.024 m, ESKF 0.130 m: passes, gating. gauge_hold off: 0.243 m (a vision-free window drifts ~1 deg/frame in its yaw gauge); the hold without moving the marginalization prior: always 0.018 m but office3 0.028 -> 0.046 m.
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
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/occlusion4.yaml --seeds 10
# --jobs 2`, full size, 2026-12-22): passed 10 of 10; ATE posyaw 0.0269 ± 0.0070 m (the 0.15 m
# bound is the paper's real-data figure; the sim is far kinder (exact calibration, no lens
# distortion: issue 'Sensor realism'), so the regression bound below gates); init 0.4 s, visual
# rejoin 0.4 s on every seed (1.5 s / 1.0 s: the paper's init time and issue #7's rejoin
# requirement).
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 0.048, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 0.15}
  init: {mode: wheel_dynamic, time_max_s: 1.5}
  # Issue #7: visual factors rejoin within 1 s after the occlusion ends (first solve with landmarks)
  visual_rejoin: {after: occlusion, within_s: 1.0}
  baselines: {must_beat: [eskf]}
quick:
  duration: 20
  sensors: {camera: {width: 320, height: 240}}
