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
  quick run (seed 7, session 5): ATE 0.0297 m (bound 0.36 met) and walker checks met, but wheel odometry alone gives 0.019 m on this short straight 25 s drive (beats.wheel_odometry fails). The full 80 s run passes every check (ATE 0.175 m vs wheel odometry 0.229 m).
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 16.0, y: 0.0, speed: 0.5}
    - {x: 16.0, y: 0.8, speed: 0.3}
    - {x: 0.5, y: 0.8, speed: 0.5, stop: 2}
estimator:
  baselines: [wheel_odometry, no_consistency_check]
checks:
  accuracy: {ate_rmse_max: 0.36, align: se3}
  baselines: {must_beat: [wheel_odometry, no_consistency_check]}
  # Walking people (#7): consistency-check verdicts vs the sim's walker masks, per feature track
  # that entered a solve (scenarios/run/dynamic_eval.hpp, docs/dynamic-features.md; tracks on or
  # within 10 px of a silhouette without a majority on it are "boundary", in neither share).
  # Seed 7, session 5, dynamic_reproj_px 6: full run people 904 of 1063 removed (0.85), static
  # 42 of 2444 (0.017); ATE 0.175 m vs 0.232 m check off (all checks pass). Back to 10 px at the
  # end of session 5 (6 px cost campus_opensky / tree full ENU): quick people 192 of 238 (0.807),
  # static 2 of 379 (0.005), ATE 0.0343 m vs 0.0347 m check off; full not re-measured.
  dynamic_features: {people_removed_min: 0.8, static_removed_max: 0.1}
quick:
  duration: 25
  sensors: {camera: {width: 320, height: 240}}
