# Hall1 (paper): people walking in front of and across the camera.
name: hall1
description: >
  A hall with 10 walking people crossing the route (x = 2..15.5 m): drive 16 m out and back.
  The moving-consistency check must remove the features on people; the estimate must be better
  than the same estimator with the check off.
world: hall
duration: 80
seed: 7
gating: false
gating_reason: >
  quick run (seed 7, 320x240, 25 s, 2026-12-15): ATE 0.0209 m (bound 0.36 m met), people 203 of 237 removed (0.857), static 7 of 371 (0.019), check off 0.0393 m; but wheel odometry alone gives 0.0190 m on this short straight drive (beats.wheel_odometry fails). The full 80 s run passes every check: ATE 0.1365 m vs wheel odometry 0.2286 m and check off 0.1601 m, people 844 of 988 (0.854), static 35 of 2348 (0.015).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 16.0, y: 0.0, speed: 0.5}
    - {x: 16.0, y: 0.8, speed: 0.3}
    - {x: 0.5, y: 0.8, speed: 0.5, stop: 2}
estimator:
  baselines: [wheel_odometry, no_consistency_check]
checks:
  accuracy: {ate_rmse_max: 0.36}
  baselines: {must_beat: [wheel_odometry, no_consistency_check]}
  # Walking people (#7): consistency-check verdicts vs the sim's walker masks, per feature track
  # that entered a solve (scenarios/run/dynamic_eval.hpp, docs/dynamic-features.md; tracks on or
  # within 10 px of a silhouette without a majority on it are "boundary", in neither share).
  # Seed 7, 2026-12-15, dynamic_reproj_px 6: full run people 904 of 1063 removed (0.85), static
  # 42 of 2444 (0.017); ATE 0.175 m vs 0.232 m check off (all checks pass). Back to 10 px at the
  # later on 2026-12-15 (6 px cost campus_opensky / tree full ENU): quick people 192 of 238 (0.807),
  # static 2 of 379 (0.005), ATE 0.0343 m vs 0.0347 m check off. Full at 10 px (2026-12-15):
  # people 0.764, fails. 2026-12-15, bound relative to the frame's median residual (6 x median,
  # within 6-10 px): full people 0.854, static 0.015; quick 0.857 / 0.019.
  dynamic_features: {people_removed_min: 0.8, static_removed_max: 0.1}
quick:
  duration: 25
  sensors: {camera: {width: 320, height: 240}}
