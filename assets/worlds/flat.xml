<!-- Plain flat floor for tests: 40 m x 40 m concrete-like plane, friction 1.0. -->
<mujoco model="gf_flat">
  <statistic extent="5" center="0 0 0.5"/>
  <visual>
    <map znear="0.01" zfar="100"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.6 0.6 0.6" rgb2="0.4 0.4 0.4"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="40 40"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 10" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="20 20 0.1" material="grid" friction="1.0 0.005 0.0001"/>
  </worldbody>
</mujoco>
