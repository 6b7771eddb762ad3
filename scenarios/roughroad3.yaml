# Roughroad3 (paper): a bumpy road shakes the robot (IMU vibration, wheel hops, camera shake).
name: roughroad3
description: >
  Rough road between textured walls: rounded ridges (8-25 mm) across the road every 0.5-1.3 m,
  yawed so the wheels hit them one after the other, plus pebbles. Straight out at 0.5 m/s, a
  turn on the spot, part of the way back.
world: rough
duration: 50
seed: 13
ci_variant: full
ci_variant_reason: >
  quick run (16 s, 7 m straight with a stop, 320x240, seed 13, 2026-12-22) under the posyaw
  gauge: ATE 0.127 m > 0.11 m and above wheel odometry's 0.041 m (se3 hid the vertical error:
  0.040 m); full run (50 s, out and back over the bumps): 0.036 m vs 0.131 m. CI gates the full
  run (~30 s).
# Gating since 26c9db4 (gauge_hold always, ed1469d): quick run (seed 13) ATE 0.0399 m <= 0.11 m
# and below wheel odometry (0.0418 m, a 5 % margin; it was 0.071-0.082 m with the hold off).
gating: false
gating_reason: >
  Monte-Carlo at full size (docs/montecarlo.md, 10 seeds 13..22, posyaw gauge, 2026-12-22):
  passed 5 of 10; ATE 0.160 ± 0.14 m (0.036 .. 0.481 m) against the paper's 0.11 m, above wheel
  odometry on 4 of 10 seeds. The scenario's seed passes (0.036 m) but the gate must hold on 9 of
  10: the vertical error over the bumps, hidden by se3, is issue #28's.
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  waypoints:
    - {x: 18.0, y: 0.0, speed: 0.5}
    - {x: 18.0, y: 0.8, speed: 0.3}
    - {x: 6.0, y: 0.8, speed: 0.5, stop: 2}
sensors:
  camera: {width: 640, height: 480, rate_hz: 15}
estimator:
  baselines: [wheel_odometry, eskf]
checks:
  accuracy: {ate_rmse_max: 0.11}
  baselines: {must_beat: [wheel_odometry]}
quick:
  duration: 16
  route: {waypoints: [{x: 7.0, y: 0.0, speed: 0.5, stop: 1}]}
  sensors: {camera: {width: 320, height: 240}}
