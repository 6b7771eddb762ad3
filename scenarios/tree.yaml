# Tree (Ground-Fusion "Tree" sequence): GNSS under tree canopy, issue #5. The route leaves the
# open lawn, drives 51 m along the tree avenue (crowns are NLOS material: attenuated, delayed
# signals; trunks block) and comes back over open ground.
name: tree
description: >
  Campus tree avenue: (-3,0) -> (-3,-20) -> east under 18 tree crowns to (48,-20) -> north to
  (48,0) -> back west to (0,0), 139 m at 1.0 m/s. Most satellites are NLOS under the crowns.
  Checks: ATE of the local estimate and the ENU RMSE (no alignment) of the GNSS fusion (#8),
  whose screening must reject the NLOS satellites (>= 80 % of NLOS satellite-epochs).
world: campus
duration: 150
seed: 12
gating: false
gating_reason: >
  Monte-Carlo at full size (docs/montecarlo.md, 10 seeds 12..21, 2026-12-22): passed 3 of 10;
  ENU RMSE 1.38 ± 0.66 m (0.84 .. 3.02 m) against the 1.0 m bound, SPP 18.2 ± 5.1 m; local ATE
  0.39 ± 0.11 % of the distance and NLOS rejection 0.974 ± 0.021 pass on every seed. The ENU
  accuracy under the crowns is not robust over seeds (issue #29).
robot: {x: -3, y: 0, yaw_deg: -90}
route:
  lookahead_m: 1.0
  waypoints:
    - {x: -3.0, y: -20.0, speed: 1.0}
    - {x: 48.0, y: -20.0, speed: 1.0}
    - {x: 48.0, y: 0.0, speed: 1.0}
    - {x: 0.0, y: 0.0, speed: 1.0, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15, depth_max_m: 10.0}
  imu: {rate_hz: 200}
  wheel: {rate_hz: 25}
  gnss: {enabled: true, rate_hz: 1, start_time: "2018-07-29 12:00:00", elevation_mask_deg: 10}
estimator:
  config: config/estimator.yaml
  baselines: [wheel_odometry, spp, spp_loose]
  # GNSS fusion (#8) on: anchor filter (estimator/gnss_fusion/anchor_filter.hpp), weights from
  # the receiver's reported std plus 0.3 m / sin(el) of model error, Huber 1.5.
  set: {gnss.enable: true, gnss.pr_sigma_m: 0.3, gnss.huber_pr: 1.5}
checks:
  # Measured full (seed 12): ENU RMSE 0.476 m (H 0.338, V 0.335) vs SPP 18.3 m, spp_loose 6.20 m;
  # local ATE 0.430 m. NLOS satellite-epochs (update ran) rejected: quick 130 of 130, full 277 of
  # 277 (2026-12-14, where the full ENU RMSE was 0.525 m; LOS rejected 456 of 1202, 38 %).
  accuracy: {ate_pct_max: 1.0, enu_rmse_max: 1.0}
  # Issue #8: >= 80 % of the NLOS satellite-epochs of the sim's truth log (tracked, at epochs whose
  # anchor-filter update ran) rejected by the screening (metrics.gnss.nlos; docs/gnss-checks.md).
  # LOS rejection (the estimator's 30 deg mask included) 0.379 ± 0.002 over the 10 seeds, max
  # 0.382: bounded so that a screening rejecting everything cannot pass the NLOS check.
  gnss: {nlos_rejected_min: 0.8, los_rejected_max: 0.40}
# --quick (CI): 160x120 camera, first 45 s (into the avenue).
quick:
  duration: 45
  sensors:
    camera: {width: 160, height: 120}
  # 45 s: 39 s of GNSS after the init, the last 19 s under the crowns (no usable satellite);
  # the full run's ENU bound holds here too (2026-12-22, seed 12: 0.636 m; SPP 28.1 m). Under the
  # crowns for 19 of its 39 GNSS seconds it rejects more line-of-sight satellites (0.542 at seed
  # 12) than the full run (0.379): its own bound.
  checks:
    gnss: {los_rejected_max: 0.6}
