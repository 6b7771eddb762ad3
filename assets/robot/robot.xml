<!--
  Ground-Fusion testbed robot: Pioneer / Scout-mini class differential drive, ~19.5 kg.
  Included by the simulator after the world file (see sim/world/scene_loader.cpp).

  Frames (all lengths m):
    b  body "base": origin at the wheel-axle midpoint (height = wheel radius above ground),
       x forward, y left, z up.  The free joint's qpos is T_w_b.
    i  site "imu": pos (-0.05 0.02 0.12) in b, axes aligned with b.
    c  camera "rgbd": pos (0.17 0 0.22) in b, looking along +x_b.  MuJoCo cameras look
       along -Z with +Y up; the optical frame (x right, y down, z forward) is the MuJoCo
       camera frame rotated 180 deg about its x axis, so R_b_c(optical) has columns
       x_c = -y_b, y_c = -z_b, z_c = +x_b.
    g  site "gnss": antenna phase centre, pos (-0.20 0 0.45) in b.
    o  wheel odometer frame = b.
  Wheels: radius 0.0825 m, track (centre-to-centre) 0.38 m; collision shape is a sphere of
  the wheel radius (one smooth contact point, no cylinder-edge chatter), visual is a cylinder.
  Caster: one rear ball caster (sphere r 0.03 on a damped ball joint, rolls in any direction;
  a sliding low-friction sphere gave a 125 Hz stick-slip limit cycle of +-2 m/s^2).
-->
<mujoco model="gf_robot">
  <compiler autolimits="true"/>
  <option timestep="0.001" integrator="implicit"/>

  <default>
    <default class="gf_wheel">
      <joint type="hinge" axis="0 1 0" armature="0.01" damping="0.02"/>
      <geom type="sphere" size="0.0825" condim="3" priority="1" friction="1.0 0.005 0.0001"
            solref="0.01 1" solimp="0.95 0.99 0.001" rgba="0.1 0.1 0.1 1"/>
    </default>
    <default class="gf_visual">
      <geom contype="0" conaffinity="0" group="1" density="0"/>
    </default>
  </default>

  <worldbody>
    <body name="base" pos="0 0 0.0825">
      <freejoint name="base_free"/>
      <!-- chassis: 16 kg aluminium box behind the axle (CoM behind the axle, ahead of caster) -->
      <geom name="chassis" type="box" size="0.25 0.17 0.07" pos="-0.08 0 0.04" mass="16"
            rgba="0.8 0.45 0.1 1"/>
      <!-- sensor mast with camera and GNSS antenna (camera parts in group 3: the renderer
           does not draw them, so the camera does not see its own housing) -->
      <geom name="cam_housing" type="box" size="0.013 0.045 0.013" pos="0.17 0 0.22" mass="0.3" group="3"
            contype="0" conaffinity="0" rgba="0.2 0.2 0.2 1"/>
      <geom name="cam_post" type="cylinder" size="0.01 0.05" pos="0.17 0 0.16" mass="0.1" group="3"
            contype="0" conaffinity="0" rgba="0.3 0.3 0.3 1"/>
      <geom name="gnss_mast" type="cylinder" size="0.01 0.14" pos="-0.20 0 0.31" mass="0.2"
            contype="0" conaffinity="0" rgba="0.3 0.3 0.3 1"/>
      <geom name="gnss_antenna" type="cylinder" size="0.045 0.01" pos="-0.20 0 0.45" mass="0.2"
            contype="0" conaffinity="0" rgba="0.9 0.9 0.9 1"/>
      <!-- rear caster: low-friction sliding sphere; bottom touches the ground -->
      <body name="caster" pos="-0.30 0 -0.0525">
        <joint name="caster" type="ball" damping="0.0005" armature="0.0002"/>
        <geom name="caster" type="sphere" size="0.03" mass="0.2" condim="3" priority="2"
              friction="1.0 0.005 0.0001" solref="0.01 1" solimp="0.95 0.99 0.001"/>
      </body>
      <site name="imu" pos="-0.05 0.02 0.12" size="0.01" rgba="1 0 0 1"/>
      <site name="gnss" pos="-0.20 0 0.45" size="0.01" rgba="0 0 1 1"/>
      <camera name="rgbd" pos="0.17 0 0.22" xyaxes="0 -1 0 0 0 1" fovy="43"/>

      <body name="wheel_left" pos="0 0.19 0">
        <joint name="wheel_left" class="gf_wheel"/>
        <inertial pos="0 0 0" mass="1.2" diaginertia="0.0022 0.0041 0.0022"/>
        <geom name="wheel_left" class="gf_wheel"/>
        <geom class="gf_visual" type="cylinder" size="0.0825 0.02" zaxis="0 1 0"
              rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="wheel_right" pos="0 -0.19 0">
        <joint name="wheel_right" class="gf_wheel"/>
        <inertial pos="0 0 0" mass="1.2" diaginertia="0.0022 0.0041 0.0022"/>
        <geom name="wheel_right" class="gf_wheel"/>
        <geom class="gf_visual" type="cylinder" size="0.0825 0.02" zaxis="0 1 0"
              rgba="0.1 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- wheel motors: velocity servo, rad/s command, torque-limited (N m) -->
    <velocity name="wheel_left" joint="wheel_left" kv="8" ctrlrange="-20 20" forcerange="-10 10"/>
    <velocity name="wheel_right" joint="wheel_right" kv="8" ctrlrange="-20 20" forcerange="-10 10"/>
  </actuator>

  <sensor>
    <!-- reference only (the IMU model differentiates the site velocity, see imu_model.hpp) -->
    <accelerometer name="imu_acc" site="imu"/>
    <gyro name="imu_gyro" site="imu"/>
  </sensor>
</mujoco>
