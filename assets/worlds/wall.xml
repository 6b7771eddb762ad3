<!--
  Long plain corridor (Ground-Fusion "Wall" sequences: textureless walls, few corners).
  Corridor: x in [-3, 27] m, y in [-1.5, 1.5] m, ceiling at 2.8 m. Walls, floor and ceiling are
  untextured flat colours; the only corners are three dark door frames per side (x = 4, 12,
  20 m) and the end walls. The robot (not in this file) starts at the origin facing +x; the x
  axis from x = -2.2 to 26 is free, 1.5 m to either wall.

  Rendering as in office.xml: no shadows, no MSAA, statistic extent 10 (znear 1.5 cm,
  zfar 30 m). Camera "test_cam" for tests: 0.3 m high at the origin looking +x, fovy 43.
-->
<mujoco model="gf_wall">
  <statistic extent="10" center="0 0 1"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0" offsamples="0"/>
    <map znear="0.0015" zfar="3"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
  </visual>

  <asset>
    <material name="wall" rgba="0.82 0.81 0.78 1" specular="0"/>
    <material name="floor" rgba="0.55 0.55 0.56 1" specular="0"/>
    <material name="ceiling" rgba="0.9 0.9 0.9 1" specular="0"/>
    <material name="frame" rgba="0.3 0.25 0.2 1" specular="0"/>
  </asset>

  <default>
    <geom friction="1.0 0.005 0.0001"/>
    <light castshadow="false"/>
    <default class="frame">
      <geom type="box" material="frame" contype="0" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <light name="sun_a" directional="true" pos="0 0 3" dir="0.4 0.3 -1" diffuse="0.45 0.45 0.42"
           specular="0 0 0"/>
    <light name="sun_b" directional="true" pos="0 0 3" dir="-0.35 -0.5 -1" diffuse="0.35 0.35 0.38"
           specular="0 0 0"/>

    <camera name="test_cam" pos="0 0 0.3" xyaxes="0 -1 0 0 0 1" fovy="43"/>

    <geom name="floor" type="plane" pos="12 0 0" size="15 1.5 0.1" material="floor"/>
    <geom name="ceiling" type="box" pos="12 0 2.85" size="15.1 1.6 0.05" material="ceiling"/>
    <geom name="wall_north" type="box" pos="12 1.55 1.4" size="15.1 1.4 0.05" xyaxes="1 0 0 0 0 1"
          material="wall"/>
    <geom name="wall_south" type="box" pos="12 -1.55 1.4" size="15.1 1.4 0.05" xyaxes="1 0 0 0 0 1"
          material="wall"/>
    <geom name="wall_east" type="box" pos="27.05 0 1.4" size="1.6 1.4 0.05" xyaxes="0 1 0 0 0 1"
          material="wall"/>
    <geom name="wall_west" type="box" pos="-3.05 0 1.4" size="1.6 1.4 0.05" xyaxes="0 1 0 0 0 1"
          material="wall"/>

    <!-- door frames: two posts and a lintel, 5 cm proud of the wall -->
    <geom class="frame" pos="3.55 1.48 1.05" size="0.05 0.03 1.05"/>
    <geom class="frame" pos="4.45 1.48 1.05" size="0.05 0.03 1.05"/>
    <geom class="frame" pos="4.0 1.48 2.15" size="0.5 0.03 0.05"/>
    <geom class="frame" pos="11.55 -1.48 1.05" size="0.05 0.03 1.05"/>
    <geom class="frame" pos="12.45 -1.48 1.05" size="0.05 0.03 1.05"/>
    <geom class="frame" pos="12.0 -1.48 2.15" size="0.5 0.03 0.05"/>
    <geom class="frame" pos="19.55 1.48 1.05" size="0.05 0.03 1.05"/>
    <geom class="frame" pos="20.45 1.48 1.05" size="0.05 0.03 1.05"/>
    <geom class="frame" pos="20.0 1.48 2.15" size="0.5 0.03 0.05"/>
  </worldbody>
</mujoco>
