<!--
  Long textured corridor (Ground-Fusion "Corridor" sequences: zigzag driving down a corridor).
  Corridor: x in [-2, 46] m (48 m), y in [-2, 2] m, ceiling at 2.8 m. Walls are 4 m panels of
  brick, wood, plaster and warm plaster (alternating, the two sides out of phase) with posters,
  doors and notice boards, so the camera always sees texture; tiled floor, panelled ceiling.
  The robot (not in this file) starts at the origin facing +x. Free of obstacles: the band
  |y| <= 1.5 from x = -1.5 to 45 (zigzag with up to +-1.2 m lateral swing keeps 0.3 m from the
  walls). Nothing collides except floor, walls and end walls.

  Rendering as in office.xml: no shadows, no MSAA, statistic extent 10 (znear 1.5 cm,
  zfar 30 m). Camera "test_cam" for tests: 0.3 m high at the origin looking +x, fovy 43.
  Texture paths relative to this file (assets/textures, tools/make_textures.py).
-->
<mujoco model="gf_corridor">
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
    <texture name="ceiling" type="2d" file="ceiling.png"/>
    <texture name="books" type="2d" file="books.png"/>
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
    <material name="ceiling" texture="ceiling" texuniform="true" texrepeat="1 1" specular="0"/>
    <material name="books" texture="books" specular="0.05"/>
    <material name="poster_a" texture="poster_a" specular="0.1"/>
    <material name="poster_b" texture="poster_b" specular="0.1"/>
    <material name="poster_c" texture="poster_c" specular="0.1"/>
    <material name="poster_d" texture="poster_d" specular="0.1"/>
    <material name="door" texture="wood" rgba="0.7 0.5 0.35 1" specular="0.1"/>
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

    <geom name="floor" type="plane" pos="22 0 0" size="24 2 0.1" material="floor"/>
    <geom name="ceiling" type="box" pos="22 0 2.85" size="24.1 2.1 0.05" material="ceiling"/>
    <geom name="wall_east" type="box" pos="46.05 0 1.4" size="2.1 1.4 0.05" xyaxes="0 1 0 0 0 1"
          material="brick"/>
    <geom name="wall_west" type="box" pos="-2.05 0 1.4" size="2.1 1.4 0.05" xyaxes="0 1 0 0 0 1"
          material="wood_wall"/>
    <geom name="wall_n0" type="box" pos="0.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="-0.51 1.990 0.58" size="0.26 0.25 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_n1" type="box" pos="4.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="4.82 1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="4.30 1.990 1.51" size="0.26 0.32 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_n2" type="box" pos="8.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="7.19 1.990 1.24" size="0.56 0.36 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_n3" type="box" pos="12.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="12.18 1.990 0.62" size="0.41 0.41 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_n4" type="box" pos="16.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="14.84 1.990 0.83" size="0.55 0.26 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="16.31 1.990 0.69" size="0.50 0.35 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_n5" type="box" pos="20.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="20.61 1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="19.24 1.990 1.26" size="0.60 0.25 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_n6" type="box" pos="24.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="24.03 1.990 0.90" size="0.34 0.39 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_n7" type="box" pos="28.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="28.75 1.990 0.60" size="0.58 0.39 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_n8" type="box" pos="32.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="31.74 1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="30.99 1.990 0.97" size="0.27 0.48 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_n9" type="box" pos="36.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="35.42 1.990 1.00" size="0.40 0.37 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_n10" type="box" pos="40.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="41.15 1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="39.61 1.990 0.97" size="0.44 0.27 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_n11" type="box" pos="44.00 2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="44.45 1.990 1.30" size="0.53 0.27 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_s0" type="box" pos="0.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="-0.70 -1.990 0.71" size="0.53 0.48 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="-0.58 -1.990 1.09" size="0.47 0.44 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_s1" type="box" pos="4.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="4.09 -1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="2.98 -1.990 1.14" size="0.29 0.35 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_s2" type="box" pos="8.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="7.60 -1.990 1.56" size="0.48 0.36 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_s3" type="box" pos="12.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="11.51 -1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="11.82 -1.990 1.14" size="0.31 0.36 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_s4" type="box" pos="16.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="15.66 -1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom name="wall_s5" type="box" pos="20.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="18.93 -1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom name="wall_s6" type="box" pos="24.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="23.60 -1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="25.19 -1.990 0.95" size="0.48 0.46 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_s7" type="box" pos="28.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="26.83 -1.990 0.84" size="0.56 0.50 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_s8" type="box" pos="32.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="32.88 -1.990 1.38" size="0.40 0.44 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="30.92 -1.990 1.00" size="0.41 0.24 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_s9" type="box" pos="36.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="36.54 -1.990 0.57" size="0.57 0.33 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="34.96 -1.990 1.32" size="0.46 0.22 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_s10" type="box" pos="40.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="40.59 -1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="39.01 -1.990 0.77" size="0.47 0.48 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_s11" type="box" pos="44.00 -2.05 1.4" size="2 1.4 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="44.35 -1.990 1.13" size="0.52 0.28 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="43.33 -1.990 1.0" size="0.45 1.0 0.008" xyaxes="1 0 0 0 0 1" material="door"/>
    <geom class="poster" pos="45.99 0 1.3" size="0.8 0.6 0.005" xyaxes="0 1 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="-1.99 0.5 1.2" size="0.6 0.5 0.005" xyaxes="0 -1 0 0 0 1" material="poster_a"/>
  </worldbody>
</mujoco>
