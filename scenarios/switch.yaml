# Switch (Ground-Fusion "Switch" sequence): outdoor -> indoor -> outdoor. The robot drives from
# the open lawn through the 4 m door into the campus hall (walls and roof block every
# satellite), turns inside and drives out again.
name: switch
description: >
  Campus: (40,0) east along y = 0 through the hall door (x = 70) to (82,0), a loop inside the
  hall ((82,5), (74,5)), out through the door and back west to (40,0): ~93 m at 0.6-1.0 m/s.
  GNSS at 1 Hz: full sky outside, no satellite inside the hall; GNSS fusion (#8) on. The check
  is the ATE of the local RGB-D + IMU + wheel estimate (paper: 1.32 m).
world: campus
duration: 115
seed: 13
# Gating since 26c9db4 (gauge_hold always, ed1469d): quick run (seed 13, 160x120, 45 s) ATE
# 0.137 m <= 1.32 m (was 1.49 m with the gauge hold off: the vision-poor outdoor stretch let the
# window's yaw drift 35 deg near the door).
gating: true
ci_variant: full
ci_variant_reason: >
  quick run (66 s, 160x120) on 10 seeds (docs/montecarlo-quick.md, commit 0551cab, 2026-12-22)
  passes on 5: on seeds 18, 19, 20, 22 a wheel_inconsistent reset at 44.7-45.3 s, as the robot
  drives out of the hall, leaves the trajectory 9-10 m off (ATE 9.1-10.3 m; seed 17 loses to spp_loose
  without a reset, 0.88 vs 0.60 m); ATE posyaw 4.1 +- 4.9 m over the ten. The full run passes on 10 of 10
  (docs/montecarlo.md).
robot: {x: 40, y: 0, yaw_deg: 0}
route:
  lookahead_m: 1.0
  waypoints:
    - {x: 66.0, y: 0.0, speed: 1.0}
    - {x: 82.0, y: 0.0, speed: 0.8}
    - {x: 82.0, y: 5.0, speed: 0.6}
    - {x: 74.0, y: 5.0, speed: 0.6}
    - {x: 72.0, y: 0.0, speed: 0.6}
    - {x: 60.0, y: 0.0, speed: 0.8}
    - {x: 40.0, y: 0.0, speed: 1.0, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15, depth_max_m: 10.0}
  imu: {rate_hz: 200}
  wheel: {rate_hz: 25}
  gnss: {enabled: true, rate_hz: 1, start_time: "2018-07-29 12:00:00", elevation_mask_deg: 10}
estimator:
  config: config/estimator.yaml
  baselines: [wheel_odometry, spp_loose]
  # GNSS fusion (#8) on: anchor filter (estimator/gnss_fusion/anchor_filter.hpp), weights from
  # the receiver's reported std plus 0.3 m / sin(el) of model error, Huber 1.5.
  set: {gnss.enable: true, gnss.pr_sigma_m: 0.3, gnss.huber_pr: 1.5}
# Monte-Carlo (docs/montecarlo.md, `groundfusion suite scenarios/switch.yaml --seeds 10 --jobs
# 2`, full size, 2026-12-22): passed 10 of 10; ATE posyaw 0.486 ± 0.26 m; gnss_degraded +0.534 s,
# gnss_recovered +0.067 s after the truth on every seed (the 2 s / 5 s bounds are issue #8's
# timing requirement, not a measurement).
checks:
  regression:
    - {check: accuracy.ate_rmse_m, max: 1.27, source: "docs/montecarlo.md, 10 seeds full size (scenario seed + 0..9), 2026-12-22, mean + 3 std"}
  accuracy: {ate_rmse_max: 1.32}
  baselines: {must_beat: [spp_loose]}  # #8: better than a loosely-coupled SPP fusion
  # #8: gnss_degraded within 2 s after entering the hall, gnss_recovered within 5 s after
  # leaving it; "entering" = the first epoch at which at most 3 satellites at 30 deg or higher
  # (the estimator's default mask) reach the antenna (sim truth).
  gnss: {degraded_within_s: 2.0, recovered_within_s: 5.0, outage_min_elevation_deg: 30}
# --quick (CI): 160x120 camera, a shorter turn inside the hall so that the robot is out of the
# door again at ~56 s and the recovery is timed (an outage open at the run's end is "not
# measured", a failure).
quick:
  duration: 66
  route:
    lookahead_m: 1.0
    waypoints:
      - {x: 66.0, y: 0.0, speed: 1.0}
      - {x: 76.0, y: 0.0, speed: 0.8}
      - {x: 76.0, y: 3.0, speed: 0.6}
      - {x: 73.0, y: 3.0, speed: 0.6}
      - {x: 72.0, y: 0.0, speed: 0.6}
      - {x: 60.0, y: 0.0, speed: 0.8}
  sensors:
    camera: {width: 160, height: 120}
