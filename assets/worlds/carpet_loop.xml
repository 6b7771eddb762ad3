<!--
  Hall with a slippery carpeted loop aisle (Ground-Fusion "Loop" sequences: wheels slip on a
  carpet on turns and when accelerating). Hall: x in [-5, 15] m, y in [-4, 11] m, walls 3 m
  high with textured panels and posters, no ceiling drawn (open, lit hall).
  Carpet loop: 1.6 m wide aisle around the rectangle with centre line x in [-1, 11],
  y in [0, 7] (38 m per lap). The robot (not in this file) starts at the origin facing +x,
  on the south leg. The carpet's top is the level z = 0; the bare concrete floor around it lies
  3 mm lower (plane at z = -0.003), so the whole drive is on carpet.
  Carpet contact: geoms "carpet_*" have contact priority 3 (above the wheels' 1 and the
  caster's 2), so their friction 0.15 / 0.005 / 0.0001 (sliding / torsional / rolling) is the
  contact's: the 10 N m wheel motors of assets/robot/robot.xml spin the wheels on it under hard
  acceleration (> ~0.8 m/s^2) and in fast turns. Inside the loop: textured boxes and shelves
  (collision-free, 0.6 m from the aisle edge) give the camera near texture.

  Rendering as in office.xml: no shadows, no MSAA, statistic extent 10 (znear 1.5 cm,
  zfar 30 m). Camera "test_cam" for tests: 0.3 m high at the origin looking +x, fovy 43.
-->
<mujoco model="gf_carpet_loop">
  <compiler texturedir="../textures/"/>
  <statistic extent="10" center="0 0 1"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0" offsamples="0"/>
    <map znear="0.0015" zfar="3"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
  </visual>

  <asset>
    <texture name="brick" type="2d" file="brick.png"/>
    <texture name="wood" type="2d" file="wood.png"/>
    <texture name="plaster" type="2d" file="plaster.png"/>
    <texture name="tiles" type="2d" file="tiles.png"/>
    <texture name="carpet" type="2d" file="carpet.png"/>
    <texture name="ceiling" type="2d" file="ceiling.png"/>
    <texture name="books" type="2d" file="books.png"/>
    <texture name="cardboard" type="cube" file="cardboard.png"/>
    <texture name="poster_a" type="2d" file="poster_a.png"/>
    <texture name="poster_b" type="2d" file="poster_b.png"/>
    <texture name="poster_c" type="2d" file="poster_c.png"/>
    <texture name="poster_d" type="2d" file="poster_d.png"/>
    <material name="brick" texture="brick" texuniform="true" texrepeat="1 1" specular="0.05"/>
    <material name="wood_wall" texture="wood" texuniform="true" texrepeat="1.3 1.3" specular="0.1"/>
    <material name="plaster" texture="plaster" texuniform="true" texrepeat="0.5 0.5" specular="0.05"/>
    <material name="plaster_warm" texture="plaster" texuniform="true" texrepeat="0.7 0.7"
              rgba="1 0.9 0.75 1" specular="0.05"/>
    <material name="floor" texture="tiles" texuniform="true" texrepeat="0.5 0.5" rgba="0.8 0.8 0.8 1"
              specular="0.1"/>
    <material name="concrete" texture="plaster" texuniform="true" texrepeat="0.3 0.3"
              rgba="0.6 0.6 0.62 1" specular="0.05"/>
    <material name="asphalt" texture="carpet" texuniform="true" texrepeat="1 1"
              rgba="0.45 0.45 0.45 1" specular="0"/>
    <material name="carpet" texture="carpet" texuniform="true" texrepeat="1.5 1.5"
              rgba="0.9 0.55 0.5 1" specular="0"/>
    <material name="ceiling" texture="ceiling" texuniform="true" texrepeat="1 1" specular="0"/>
    <material name="books" texture="books" specular="0.05"/>
    <material name="cardboard" texture="cardboard" specular="0"/>
    <material name="poster_a" texture="poster_a" specular="0.1"/>
    <material name="poster_b" texture="poster_b" specular="0.1"/>
    <material name="poster_c" texture="poster_c" specular="0.1"/>
    <material name="poster_d" texture="poster_d" specular="0.1"/>
    <material name="bump" rgba="0.85 0.75 0.2 1" specular="0.1"/>
  </asset>

  <default>
    <geom friction="1.0 0.005 0.0001"/>
    <light castshadow="false"/>
    <default class="poster">
      <geom type="box" contype="0" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <light name="sun_a" directional="true" pos="0 0 3" dir="0.4 0.3 -1" diffuse="0.45 0.45 0.42"
           specular="0.05 0.05 0.05"/>
    <light name="sun_b" directional="true" pos="0 0 3" dir="-0.35 -0.5 -1" diffuse="0.35 0.35 0.38"
           specular="0.05 0.05 0.05"/>

    <camera name="test_cam" pos="0 0 0.3" xyaxes="0 -1 0 0 0 1" fovy="43"/>
    <geom name="floor" type="plane" pos="5 3.5 -0.003" size="10 7.5 0.1" material="concrete"/>
    <!-- carpet loop: top at z = 0, friction 0.15, contact priority 3 -->
    <geom name="carpet_s" type="box" pos="5 0 -0.0015" size="6.8 0.8 0.0015" material="carpet"
          priority="3" friction="0.15 0.005 0.0001"/>
    <geom name="carpet_n" type="box" pos="5 7 -0.0015" size="6.8 0.8 0.0015" material="carpet"
          priority="3" friction="0.15 0.005 0.0001"/>
    <geom name="carpet_w" type="box" pos="-1 3.5 -0.0015" size="0.8 2.7 0.0015" material="carpet"
          priority="3" friction="0.15 0.005 0.0001"/>
    <geom name="carpet_e" type="box" pos="11 3.5 -0.0015" size="0.8 2.7 0.0015" material="carpet"
          priority="3" friction="0.15 0.005 0.0001"/>
    <geom name="wall_s0" type="box" pos="-3.000 -4.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="-3.99 -3.990 0.79" size="0.43 0.30 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom class="poster" pos="-2.33 -3.990 1.43" size="0.44 0.23 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_s1" type="box" pos="1.000 -4.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="0.35 -3.990 1.11" size="0.29 0.36 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_s2" type="box" pos="5.000 -4.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="5.17 -3.990 0.66" size="0.37 0.29 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom class="poster" pos="3.85 -3.990 1.57" size="0.32 0.41 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_s3" type="box" pos="9.000 -4.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="9.20 -3.990 0.99" size="0.56 0.44 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_s4" type="box" pos="13.000 -4.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="13.10 -3.990 1.21" size="0.32 0.22 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_n0" type="box" pos="-3.000 11.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="-4.01 10.990 1.03" size="0.50 0.22 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="-1.84 10.990 1.27" size="0.58 0.23 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_n1" type="box" pos="1.000 11.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="-0.21 10.990 0.95" size="0.55 0.44 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom class="poster" pos="1.39 10.990 0.86" size="0.31 0.28 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_n2" type="box" pos="5.000 11.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="3.94 10.990 1.45" size="0.59 0.47 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="4.06 10.990 1.47" size="0.43 0.33 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_n3" type="box" pos="9.000 11.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="10.26 10.990 0.94" size="0.25 0.50 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_n4" type="box" pos="13.000 11.050 1.500" size="2.000 1.500 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="12.26 10.990 1.28" size="0.56 0.27 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_w0" type="box" pos="-5.050 -2.125 1.500" size="1.875 1.500 0.05" xyaxes="0 1 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="-4.990 -2.39 1.39" size="0.54 0.41 0.005" xyaxes="0 1 0 0 0 1" material="poster_a"/>
    <geom name="wall_w1" type="box" pos="-5.050 1.625 1.500" size="1.875 1.500 0.05" xyaxes="0 1 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="-4.990 1.35 0.67" size="0.46 0.21 0.005" xyaxes="0 1 0 0 0 1" material="poster_c"/>
    <geom name="wall_w2" type="box" pos="-5.050 5.375 1.500" size="1.875 1.500 0.05" xyaxes="0 1 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="-4.990 5.63 1.11" size="0.53 0.33 0.005" xyaxes="0 1 0 0 0 1" material="poster_d"/>
    <geom name="wall_w3" type="box" pos="-5.050 9.125 1.500" size="1.875 1.500 0.05" xyaxes="0 1 0 0 0 1" material="brick"/>
    <geom class="poster" pos="-4.990 8.42 1.00" size="0.28 0.38 0.005" xyaxes="0 1 0 0 0 1" material="poster_b"/>
    <geom class="poster" pos="-4.990 9.59 0.53" size="0.26 0.46 0.005" xyaxes="0 1 0 0 0 1" material="poster_d"/>
    <geom name="wall_e0" type="box" pos="15.050 -2.125 1.500" size="1.875 1.500 0.05" xyaxes="0 1 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="14.990 -2.99 0.50" size="0.44 0.47 0.005" xyaxes="0 1 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="14.990 -1.31 0.57" size="0.53 0.28 0.005" xyaxes="0 1 0 0 0 1" material="books"/>
    <geom name="wall_e1" type="box" pos="15.050 1.625 1.500" size="1.875 1.500 0.05" xyaxes="0 1 0 0 0 1" material="brick"/>
    <geom class="poster" pos="14.990 2.66 1.49" size="0.44 0.23 0.005" xyaxes="0 1 0 0 0 1" material="poster_b"/>
    <geom class="poster" pos="14.990 1.14 0.78" size="0.27 0.42 0.005" xyaxes="0 1 0 0 0 1" material="poster_c"/>
    <geom name="wall_e2" type="box" pos="15.050 5.375 1.500" size="1.875 1.500 0.05" xyaxes="0 1 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="14.990 5.08 1.53" size="0.37 0.47 0.005" xyaxes="0 1 0 0 0 1" material="poster_a"/>
    <geom class="poster" pos="14.990 6.54 0.99" size="0.55 0.42 0.005" xyaxes="0 1 0 0 0 1" material="poster_b"/>
    <geom name="wall_e3" type="box" pos="15.050 9.125 1.500" size="1.875 1.500 0.05" xyaxes="0 1 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="14.990 9.18 1.37" size="0.26 0.36 0.005" xyaxes="0 1 0 0 0 1" material="books"/>
    <geom type="box" pos="8.66 2.26 0.8" size="0.2 0.7 0.8" euler="0 0 103" material="books" contype="0" conaffinity="0"/>
    <geom type="box" pos="3.49 4.42 0.37" size="0.37 0.37 0.37" euler="0 0 41" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="7.40 5.29 0.22" size="0.22 0.22 0.22" euler="0 0 70" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="2.55 1.65 0.42" size="0.42 0.42 0.42" euler="0 0 50" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="8.95 4.11 0.8" size="0.2 0.7 0.8" euler="0 0 95" material="books" contype="0" conaffinity="0"/>
    <geom type="box" pos="1.76 4.13 0.36" size="0.36 0.36 0.36" euler="0 0 59" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="9.23 2.08 0.8" size="0.2 0.7 0.8" euler="0 0 15" material="books" contype="0" conaffinity="0"/>
    <geom type="box" pos="4.23 4.57 0.41" size="0.41 0.41 0.41" euler="0 0 12" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="1.24 4.99 0.35" size="0.35 0.35 0.35" euler="0 0 78" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="7.14 1.98 0.42" size="0.42 0.42 0.42" euler="0 0 14" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="1.99 1.87 0.8" size="0.2 0.7 0.8" euler="0 0 151" material="books" contype="0" conaffinity="0"/>
    <geom type="box" pos="5.38 4.92 0.33" size="0.33 0.33 0.33" euler="0 0 64" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="2.68 4.68 0.42" size="0.42 0.42 0.42" euler="0 0 75" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="4.77 1.84 0.22" size="0.22 0.22 0.22" euler="0 0 24" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="6.48 -3.30 0.30" size="0.30 0.30 0.30" euler="0 0 60" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="4.16 -3.30 0.38" size="0.38 0.38 0.38" euler="0 0 78" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="1.64 -3.30 0.28" size="0.28 0.28 0.28" euler="0 0 17" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="4.28 -3.30 0.44" size="0.44 0.44 0.44" euler="0 0 49" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="4.80 -3.30 0.41" size="0.41 0.41 0.41" euler="0 0 74" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="0.96 -3.30 0.29" size="0.29 0.29 0.29" euler="0 0 73" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="0.98 10.30 0.32" size="0.32 0.32 0.32" euler="0 0 27" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="-3.44 10.30 0.26" size="0.26 0.26 0.26" euler="0 0 68" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="10.93 10.30 0.44" size="0.44 0.44 0.44" euler="0 0 54" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="5.73 10.30 0.44" size="0.44 0.44 0.44" euler="0 0 12" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="-2.13 10.30 0.26" size="0.26 0.26 0.26" euler="0 0 87" material="cardboard" contype="0" conaffinity="0"/>
    <geom type="box" pos="5.35 -3.30 0.44" size="0.44 0.44 0.44" euler="0 0 41" material="cardboard" contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
