<!--
  Hall with walking people (Ground-Fusion "Hall" sequences: dynamic objects in view).
  Hall: x in [-4, 20] m, y in [-8, 8] m, ceiling at 4 m; plain plaster walls with a few
  posters (little static texture), plain concrete-like floor. The robot (not in this file) starts at the
  origin facing +x; the x axis from x = -3 to 18 is free of static obstacles.

  People: 10 walkers gf_person_0..9 (1.8 m tall: legs, textured shirt, arms, head), mocap bodies
  moved by sim/faults/people.hpp along closed ellipses gf_person_<k>_path = (cx cy rx ry
  period_s phase_rad), 1.0-1.4 m/s, crossing the robot's route and camera view between x = 2
  and 15.5 m. Visual only (contype 0): they never push the robot.

  Rendering as in office.xml: no shadows, no MSAA, statistic extent 10 (znear 1.5 cm,
  zfar 30 m). Camera "test_cam" for tests: 0.3 m high at the origin looking +x, fovy 43.
-->
<mujoco model="gf_hall">
  <compiler texturedir="../textures/"/>
  <statistic extent="10" center="0 0 1"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0" offsamples="0"/>
    <map znear="0.0015" zfar="3"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
  </visual>

  <asset>
    <texture name="plaster" type="2d" file="plaster.png"/>
    <texture name="carpet" type="2d" file="carpet.png"/>
    <texture name="ceiling" type="2d" file="ceiling.png"/>
    <texture name="books" type="2d" file="books.png"/>
    <texture name="poster_a" type="2d" file="poster_a.png"/>
    <texture name="poster_b" type="2d" file="poster_b.png"/>
    <texture name="poster_c" type="2d" file="poster_c.png"/>
    <texture name="poster_d" type="2d" file="poster_d.png"/>
    <material name="plaster" texture="plaster" texuniform="true" texrepeat="0.5 0.5" specular="0.05"/>
    <material name="floor" texture="plaster" texuniform="true" texrepeat="0.3 0.3" rgba="0.6 0.6 0.62 1"
              specular="0.05"/>
    <material name="ceiling" texture="ceiling" texuniform="true" texrepeat="1 1" specular="0"/>
    <material name="poster_a" texture="poster_a" specular="0.1"/>
    <material name="poster_c" texture="poster_c" specular="0.1"/>
    <material name="shirt_books" texture="books" texuniform="true" texrepeat="4 4" specular="0"/>
    <material name="shirt_poster_a" texture="poster_a" texuniform="true" texrepeat="3 3" specular="0"/>
    <material name="shirt_poster_b" texture="poster_b" texuniform="true" texrepeat="3 3" specular="0"/>
    <material name="shirt_poster_c" texture="poster_c" texuniform="true" texrepeat="3 3" specular="0"/>
    <material name="shirt_poster_d" texture="poster_d" texuniform="true" texrepeat="3 3" specular="0"/>
    <material name="trousers" texture="carpet" texuniform="true" texrepeat="8 8"
              rgba="0.6 0.7 1 1" specular="0"/>
    <material name="skin" rgba="0.85 0.65 0.5 1" specular="0.1"/>
  </asset>

  <custom>
    <numeric name="gf_person_0_path" data="2.5 0.0 0.6 2.2 9.5306 0.0000"/>
    <numeric name="gf_person_1_path" data="4.0 0.3 1.0 2.8 9.6237 2.4000"/>
    <numeric name="gf_person_2_path" data="5.5 -0.4 0.5 2.5 8.9194 4.7999"/>
    <numeric name="gf_person_3_path" data="7.0 0.2 1.2 3.0 13.2203 0.9167"/>
    <numeric name="gf_person_4_path" data="8.5 -0.2 0.7 2.4 7.7356 3.3167"/>
    <numeric name="gf_person_5_path" data="10.0 0.5 1.0 3.2 11.5499 5.7166"/>
    <numeric name="gf_person_6_path" data="11.5 -0.3 0.6 2.6 10.1586 1.8334"/>
    <numeric name="gf_person_7_path" data="13.0 0.1 1.1 2.9 9.4365 4.2334"/>
    <numeric name="gf_person_8_path" data="14.5 0.0 0.8 2.3 8.1457 0.3501"/>
    <numeric name="gf_person_9_path" data="3.2 -0.6 1.4 1.8 8.9051 2.7501"/>
  </custom>

  <default>
    <geom friction="1.0 0.005 0.0001"/>
    <light castshadow="false"/>
    <default class="person">
      <geom contype="0" conaffinity="0"/>
    </default>
    <default class="poster">
      <geom type="box" contype="0" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <light name="sun_a" directional="true" pos="0 0 4" dir="0.4 0.3 -1" diffuse="0.45 0.45 0.42"
           specular="0.05 0.05 0.05"/>
    <light name="sun_b" directional="true" pos="0 0 4" dir="-0.35 -0.5 -1" diffuse="0.35 0.35 0.38"
           specular="0.05 0.05 0.05"/>

    <camera name="test_cam" pos="0 0 0.3" xyaxes="0 -1 0 0 0 1" fovy="43"/>

    <geom name="floor" type="plane" pos="8 0 0" size="12 8 0.1" material="floor"/>
    <geom name="ceiling" type="box" pos="8 0 4.05" size="12.1 8.1 0.05" material="ceiling"/>
    <geom name="wall_north" type="box" pos="8 8.05 2" size="12.1 2 0.05" xyaxes="1 0 0 0 0 1"
          material="plaster"/>
    <geom name="wall_south" type="box" pos="8 -8.05 2" size="12.1 2 0.05" xyaxes="1 0 0 0 0 1"
          material="plaster"/>
    <geom name="wall_east" type="box" pos="20.05 0 2" size="8.1 2 0.05" xyaxes="0 1 0 0 0 1"
          material="plaster"/>
    <geom name="wall_west" type="box" pos="-4.05 0 2" size="8.1 2 0.05" xyaxes="0 1 0 0 0 1"
          material="plaster"/>
    <geom class="poster" pos="19.99 2.5 1.5" size="0.8 0.6 0.005" xyaxes="0 1 0 0 0 1" material="poster_a"/>
    <geom class="poster" pos="19.99 -3.0 1.3" size="0.6 0.5 0.005" xyaxes="0 1 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="6.0 7.99 1.5" size="0.7 0.5 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="12.0 -7.99 1.4" size="0.7 0.5 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>

    <body name="gf_person_0" mocap="true" pos="3.1 0.0 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_books"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_books"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_books"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_1" mocap="true" pos="5.0 0.3 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_poster_a"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_poster_a"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_poster_a"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_2" mocap="true" pos="6.0 -0.4 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_poster_b"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_poster_b"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_poster_b"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_3" mocap="true" pos="8.2 0.2 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_poster_c"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_poster_c"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_poster_c"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_4" mocap="true" pos="9.2 -0.2 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_poster_d"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_poster_d"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_poster_d"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_5" mocap="true" pos="11.0 0.5 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_books"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_books"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_books"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_6" mocap="true" pos="12.1 -0.3 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_poster_a"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_poster_a"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_poster_a"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_7" mocap="true" pos="14.1 0.1 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_poster_b"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_poster_b"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_poster_b"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_8" mocap="true" pos="15.3 0.0 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_poster_c"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_poster_c"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_poster_c"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
    <body name="gf_person_9" mocap="true" pos="4.6 -0.6 0">
      <geom class="person" type="capsule" fromto="0 0.1 0.08 0 0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="capsule" fromto="0 -0.1 0.08 0 -0.1 0.85" size="0.08" material="trousers"/>
      <geom class="person" type="box" pos="0 0 1.2" size="0.13 0.22 0.33" material="shirt_poster_d"/>
      <geom class="person" type="capsule" fromto="0 0.28 1.5 0.05 0.3 0.9" size="0.05" material="shirt_poster_d"/>
      <geom class="person" type="capsule" fromto="0 -0.28 1.5 0.05 -0.3 0.9" size="0.05" material="shirt_poster_d"/>
      <geom class="person" type="sphere" pos="0 0 1.68" size="0.12" material="skin"/>
    </body>
  </worldbody>
</mujoco>
