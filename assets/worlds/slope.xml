<!--
  Ramp up and down (Ground-Fusion "Slope" sequences). Hall: x in [-3, 27] m, y in [-3.5, 3.5] m,
  walls 4 m high with textured panels and posters, no ceiling drawn. Along the x axis:
  flat floor x in [-3, 4], a 12 deg ramp up over x in [4, 9] (rise 1.063 m), a plateau
  x in [9, 13] at z = 1.063 m, a 12 deg ramp down over x in [13, 18], flat floor to x = 27.
  Ramps and plateau are 5 m wide (|y| <= 2.5), tiled, friction 1.0. The robot (not in this
  file) starts at the origin facing +x; drive along y = 0 (keep |y| < 1.5).

  Rendering as in office.xml: no shadows, no MSAA, statistic extent 10 (znear 1.5 cm,
  zfar 30 m). Camera "test_cam" for tests: 0.3 m high at the origin looking +x, fovy 43.
-->
<mujoco model="gf_slope">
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
    <geom name="floor" type="plane" pos="12 0 0" size="15 3.5 0.1" material="concrete"/>
    <geom name="ramp_up" type="box" pos="6.51040 0 0.48248" size="2.55585 2.5 0.05" euler="0 -12.000 0" material="floor"/>
    <geom name="plateau" type="box" pos="11 0 0.53139" size="2 2.5 0.53139" material="floor"/>
    <geom name="ramp_down" type="box" pos="15.48960 0 0.48248" size="2.55585 2.5 0.05" euler="0 12.000 0" material="floor"/>
    <geom name="wall_s0" type="box" pos="-1.125 -3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="-1.27 -3.490 1.33" size="0.43 0.44 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_s1" type="box" pos="2.625 -3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="1.82 -3.490 0.78" size="0.46 0.40 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="2.63 -3.490 0.84" size="0.60 0.32 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_s2" type="box" pos="6.375 -3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="6.71 -3.490 1.41" size="0.45 0.50 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_s3" type="box" pos="10.125 -3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="9.26 -3.490 0.98" size="0.32 0.41 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom class="poster" pos="10.72 -3.490 0.56" size="0.29 0.27 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_s4" type="box" pos="13.875 -3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="12.94 -3.490 1.40" size="0.27 0.22 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="14.14 -3.490 0.82" size="0.51 0.31 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_s5" type="box" pos="17.625 -3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="16.83 -3.490 1.56" size="0.41 0.33 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="17.50 -3.490 1.09" size="0.58 0.37 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_s6" type="box" pos="21.375 -3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="20.58 -3.490 0.70" size="0.33 0.33 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="20.67 -3.490 1.17" size="0.43 0.42 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_s7" type="box" pos="25.125 -3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="25.68 -3.490 1.22" size="0.31 0.45 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_n0" type="box" pos="-1.125 3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="-1.77 3.490 1.14" size="0.42 0.34 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="-1.98 3.490 0.72" size="0.41 0.35 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_n1" type="box" pos="2.625 3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="1.52 3.490 1.14" size="0.29 0.23 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_n2" type="box" pos="6.375 3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="7.52 3.490 0.65" size="0.45 0.26 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="5.42 3.490 0.58" size="0.33 0.25 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_n3" type="box" pos="10.125 3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="9.42 3.490 1.51" size="0.32 0.36 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="10.59 3.490 0.57" size="0.51 0.43 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_n4" type="box" pos="13.875 3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="14.12 3.490 0.69" size="0.51 0.24 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="14.77 3.490 0.73" size="0.58 0.34 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_n5" type="box" pos="17.625 3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="17.29 3.490 1.55" size="0.44 0.20 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_n6" type="box" pos="21.375 3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="22.54 3.490 1.30" size="0.44 0.45 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="21.48 3.490 1.54" size="0.50 0.26 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_n7" type="box" pos="25.125 3.550 2.000" size="1.875 2.000 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="24.27 3.490 1.28" size="0.45 0.30 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="25.53 3.490 0.67" size="0.54 0.39 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_w0" type="box" pos="-3.050 -1.750 2.000" size="1.750 2.000 0.05" xyaxes="0 1 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="-2.990 -0.89 1.56" size="0.26 0.20 0.005" xyaxes="0 1 0 0 0 1" material="poster_c"/>
    <geom name="wall_w1" type="box" pos="-3.050 1.750 2.000" size="1.750 2.000 0.05" xyaxes="0 1 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="-2.990 0.97 1.12" size="0.54 0.28 0.005" xyaxes="0 1 0 0 0 1" material="poster_d"/>
    <geom name="wall_e0" type="box" pos="27.050 -1.750 2.000" size="1.750 2.000 0.05" xyaxes="0 1 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="26.990 -2.37 0.81" size="0.31 0.48 0.005" xyaxes="0 1 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="26.990 -0.89 1.16" size="0.31 0.50 0.005" xyaxes="0 1 0 0 0 1" material="poster_a"/>
    <geom name="wall_e1" type="box" pos="27.050 1.750 2.000" size="1.750 2.000 0.05" xyaxes="0 1 0 0 0 1" material="brick"/>
    <geom class="poster" pos="26.990 1.59 1.20" size="0.53 0.43 0.005" xyaxes="0 1 0 0 0 1" material="books"/>
  </worldbody>
</mujoco>
