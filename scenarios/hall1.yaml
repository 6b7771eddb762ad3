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
  quick run (seed 7, commit 1b84079): ATE 0.054 m (bound 0.36 met), wheel_dynamic init, but wheel odometry alone gives 0.019 m on this short straight drive. Full run (80 s): ATE 0.21 m with the estimate sinking to z = -1.25 m and pitch off ~4.7 deg in the first 20 s (dense-map evaluation, #10).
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
  # that reached the solve (scenarios/run/dynamic_eval.hpp, docs/dynamic-features.md). Quick run
  # (seed 7, not-initialised landmarks judged from their depth, dynamic_reproj_px 6): people 204
  # of 305 tracks removed (0.67, of judged 0.85; with any front-end stage 0.92), static 54 of
  # 1180 (0.046); ATE 0.0297 m vs 0.0347 m with the check off. 66 walker tracks are never judged.
  # Not met yet (people < 0.8): reported, the bounds are the issue's.
  dynamic_features: {people_removed_min: 0.8, static_removed_max: 0.1}
quick:
  duration: 25
  sensors: {camera: {width: 320, height: 240}}
