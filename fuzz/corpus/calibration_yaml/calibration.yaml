camera:
  width: 640
  height: 480
  fx: 609.27549495943379
  fy: 609.27549495943379
  cx: 319.5
  cy: 239.5
  distortion: none
  coefficients: []
  depth_min_m: 0.29999999999999999
  depth_max_m: 6
T_imu_cam:  # camera optical frame in IMU frame
  t: [0.22000000000000003, -0.02, 0.099999999999999964]
  q_xyzw: [0.5, -0.5, 0.5, -0.5]
T_imu_wheel:  # wheel odometer frame in IMU frame
  t: [0.050000000000000003, -0.02, -0.12000000000000001]
  q_xyzw: [-0, -0, -0, 1]
T_body_imu:  # IMU in robot body frame
  t: [-0.050000000000000003, 0.02, 0.12000000000000001]
  q_xyzw: [0, 0, 0, 1]
imu:
  acc_n: 0.012374
  gyr_n: 0.0030033
  acc_w: 0.00019217999999999999
  gyr_w: 5.4691999999999997e-05
  rate_hz: 200
  gravity: 9.8100000000000005
wheel:
  v_n: 0.02
  w_n: 0.050000000000000003
  rate_hz: 25
