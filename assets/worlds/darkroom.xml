<!--
  Darkroom (Ground-Fusion "Darkroom" sequences): the office of office.xml (same room, furniture,
  textures and drivable area: see its header) lit by six dimmable ceiling lamps and a weak
  window light instead of daylight. A light_change fault (sim/faults/fault_params.hpp) scales
  every light and the headlight at run time, down to near darkness (scale 0.02); the darkness
  fault lowers the camera's exposure instead. Dimming the lights keeps the sensor noise model
  honest: the camera's auto-gain raises the noise with the gain.

  Rendering as in office.xml: no shadows, no MSAA, statistic extent 10 (znear 1.5 cm,
  zfar 30 m). Camera "test_cam" for tests: 0.3 m high at the origin looking +x, fovy 43.
-->
<mujoco model="gf_darkroom">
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
    <texture name="poster_a" type="2d" file="poster_a.png"/>
    <texture name="poster_b" type="2d" file="poster_b.png"/>
    <texture name="poster_c" type="2d" file="poster_c.png"/>
    <texture name="poster_d" type="2d" file="poster_d.png"/>
    <texture name="cardboard" type="cube" file="cardboard.png"/>
    <texture name="wood_cube" type="cube" file="wood.png"/>

    <!-- texuniform: the image spans 2 m / texrepeat of surface; otherwise the image spans the face -->
    <material name="brick" texture="brick" texuniform="true" texrepeat="1 1" specular="0.05"/>
    <material name="wood_wall" texture="wood" texuniform="true" texrepeat="1.3 1.3" specular="0.1"/>
    <material name="plaster" texture="plaster" texuniform="true" texrepeat="0.5 0.5" specular="0.05"/>
    <material name="plaster_warm" texture="plaster" texuniform="true" texrepeat="0.7 0.7"
              rgba="1 0.9 0.75 1" specular="0.05"/>
    <material name="floor" texture="tiles" texuniform="true" texrepeat="0.5 0.5" rgba="0.8 0.8 0.8 1"
              specular="0.1"/>
    <material name="rug" texture="carpet" texuniform="true" texrepeat="1.5 1.5" specular="0"/>
    <material name="ceiling" texture="ceiling" texuniform="true" texrepeat="1 1" specular="0"/>
    <material name="desk_top" texture="wood" texuniform="true" texrepeat="1.5 1.5" specular="0.2"/>
    <material name="books" texture="books" specular="0.05"/>
    <material name="poster_a" texture="poster_a" specular="0.1"/>
    <material name="poster_b" texture="poster_b" specular="0.1"/>
    <material name="poster_c" texture="poster_c" specular="0.1"/>
    <material name="poster_d" texture="poster_d" specular="0.1"/>
    <material name="cardboard" texture="cardboard" specular="0"/>
    <material name="drawer" texture="wood_cube" specular="0.1"/>
    <material name="foliage" texture="carpet" texuniform="true" texrepeat="3 3"
              rgba="0.45 1 0.4 1" specular="0"/>
    <material name="metal" rgba="0.35 0.36 0.4 1" specular="0.3"/>
    <material name="screen" texture="poster_c" rgba="0.7 0.7 0.8 1" specular="0.3"/>
  </asset>

  <default>
    <geom friction="1.0 0.005 0.0001"/>
    <light castshadow="false"/>
    <!-- wall-mounted flat things: local z is the face normal, local x horizontal, y up -->
    <default class="poster">
      <geom type="box" contype="0" conaffinity="0"/>
    </default>
    <default class="desk_leg">
      <geom type="box" size="0.025 0.025 0.36" material="metal"/>
    </default>
    <default class="box">
      <geom type="box" material="cardboard"/>
    </default>
    <default class="column_face">
      <geom type="box" size="0.2 1.5 0.01" material="plaster_warm"/>
    </default>
  </default>

  <worldbody>
    <!-- six ceiling lamps (spot lights, dimmable by the light_change fault) and a weak
         window light; together about as bright as the office -->
    <light name="window" directional="true" pos="0 0 3" dir="0.4 0.3 -1" diffuse="0.3 0.3 0.32"
           specular="0 0 0"/>
    <light name="lamp_0" pos="-3.5 -2.5 2.9" dir="0 0 -1" cutoff="80" exponent="1" attenuation="1 0.05 0"
           diffuse="0.3 0.3 0.27" specular="0 0 0"/>
    <geom name="lamp_0_shade" type="cylinder" pos="-3.5 -2.5 2.97" size="0.25 0.02" rgba="1 1 0.9 1"
          contype="0" conaffinity="0"/>
    <light name="lamp_1" pos="0 -2.5 2.9" dir="0 0 -1" cutoff="80" exponent="1" attenuation="1 0.05 0"
           diffuse="0.3 0.3 0.27" specular="0 0 0"/>
    <geom name="lamp_1_shade" type="cylinder" pos="0 -2.5 2.97" size="0.25 0.02" rgba="1 1 0.9 1"
          contype="0" conaffinity="0"/>
    <light name="lamp_2" pos="3.5 -2.5 2.9" dir="0 0 -1" cutoff="80" exponent="1" attenuation="1 0.05 0"
           diffuse="0.3 0.3 0.27" specular="0 0 0"/>
    <geom name="lamp_2_shade" type="cylinder" pos="3.5 -2.5 2.97" size="0.25 0.02" rgba="1 1 0.9 1"
          contype="0" conaffinity="0"/>
    <light name="lamp_3" pos="-3.5 2.5 2.9" dir="0 0 -1" cutoff="80" exponent="1" attenuation="1 0.05 0"
           diffuse="0.3 0.3 0.27" specular="0 0 0"/>
    <geom name="lamp_3_shade" type="cylinder" pos="-3.5 2.5 2.97" size="0.25 0.02" rgba="1 1 0.9 1"
          contype="0" conaffinity="0"/>
    <light name="lamp_4" pos="0 2.5 2.9" dir="0 0 -1" cutoff="80" exponent="1" attenuation="1 0.05 0"
           diffuse="0.3 0.3 0.27" specular="0 0 0"/>
    <geom name="lamp_4_shade" type="cylinder" pos="0 2.5 2.97" size="0.25 0.02" rgba="1 1 0.9 1"
          contype="0" conaffinity="0"/>
    <light name="lamp_5" pos="3.5 2.5 2.9" dir="0 0 -1" cutoff="80" exponent="1" attenuation="1 0.05 0"
           diffuse="0.3 0.3 0.27" specular="0 0 0"/>
    <geom name="lamp_5_shade" type="cylinder" pos="3.5 2.5 2.97" size="0.25 0.02" rgba="1 1 0.9 1"
          contype="0" conaffinity="0"/>

    <camera name="test_cam" pos="0 0 0.3" xyaxes="0 -1 0 0 0 1" fovy="43"/>

    <!-- floor (collision: infinite plane), ceiling, walls (inner faces at x = +-6, y = +-5) -->
    <geom name="floor" type="plane" size="6 5 0.1" material="floor"/>
    <geom name="ceiling" type="box" pos="0 0 3.05" size="6.1 5.1 0.05" material="ceiling"/>
    <geom name="wall_north" type="box" pos="0 5.05 1.5" size="6.1 1.5 0.05" xyaxes="1 0 0 0 0 1"
          material="brick"/>
    <geom name="wall_south" type="box" pos="0 -5.05 1.5" size="6.1 1.5 0.05" xyaxes="1 0 0 0 0 1"
          material="plaster"/>
    <geom name="wall_east" type="box" pos="6.05 0 1.5" size="5.1 1.5 0.05" xyaxes="0 1 0 0 0 1"
          material="wood_wall"/>
    <geom name="wall_west" type="box" pos="-6.05 0 1.5" size="5.1 1.5 0.05" xyaxes="0 1 0 0 0 1"
          material="plaster_warm"/>
    <!-- visual rug under the south leg of the loop (no collision) -->
    <geom name="rug" type="box" pos="0 -2.5 0.001" size="2.2 0.9 0.001" material="rug"
          contype="0" conaffinity="0"/>

    <!-- posters: north wall (above desks), south wall, west wall between shelves -->
    <geom class="poster" pos="-2.7 4.99 1.55" size="0.5 0.35 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom class="poster" pos="0.0 4.99 1.6" size="0.45 0.45 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom class="poster" pos="2.4 4.99 1.5" size="0.6 0.4 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="-3.5 -4.99 0.75" size="0.45 0.35 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="-1.2 -4.99 1.4" size="0.55 0.4 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom class="poster" pos="1.3 -4.99 0.6" size="0.4 0.3 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="3.8 -4.99 1.3" size="0.5 0.5 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom class="poster" pos="-5.99 0 0.75" size="0.15 0.4 0.005" xyaxes="0 1 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="-5.99 -4.2 1.1" size="0.4 0.5 0.005" xyaxes="0 1 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="-5.99 4.2 1.0" size="0.4 0.6 0.005" xyaxes="0 1 0 0 0 1" material="poster_b"/>
    <!-- east wall: whiteboard-like poster and two small ones low down -->
    <geom class="poster" pos="5.99 0.2 1.4" size="1.2 0.6 0.005" xyaxes="0 1 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="5.99 3.6 0.6" size="0.45 0.35 0.005" xyaxes="0 1 0 0 0 1" material="poster_a"/>
    <geom class="poster" pos="5.99 -4.0 0.7" size="0.4 0.4 0.005" xyaxes="0 1 0 0 0 1" material="poster_b"/>

    <!-- desks along the north wall (back edge to the wall) -->
    <body name="desk_n1" pos="-4.0 4.55 0">
      <geom name="desk_n1_top" type="box" pos="0 0 0.74" size="0.8 0.4 0.02" material="desk_top"/>
      <geom class="desk_leg" pos="0.75 0.35 0.36"/> <geom class="desk_leg" pos="-0.75 0.35 0.36"/>
      <geom class="desk_leg" pos="0.75 -0.35 0.36"/> <geom class="desk_leg" pos="-0.75 -0.35 0.36"/>
      <geom type="box" pos="0 0.37 0.45" size="0.72 0.25 0.01" xyaxes="1 0 0 0 0 1" material="poster_b"/>
      <geom type="box" pos="0.5 0 0.33" size="0.2 0.3 0.33" material="drawer"/>
      <geom type="box" pos="-0.1 0.2 0.98" size="0.27 0.17 0.02" xyaxes="1 0 0 0 0 1" material="screen"/>
      <geom class="box" pos="-0.55 -0.1 0.9" size="0.14 0.12 0.14"/>
    </body>
    <body name="desk_n2" pos="-1.4 4.55 0">
      <geom type="box" pos="0 0 0.74" size="0.8 0.4 0.02" material="desk_top"/>
      <geom class="desk_leg" pos="0.75 0.35 0.36"/> <geom class="desk_leg" pos="-0.75 0.35 0.36"/>
      <geom class="desk_leg" pos="0.75 -0.35 0.36"/> <geom class="desk_leg" pos="-0.75 -0.35 0.36"/>
      <geom type="box" pos="0 0.37 0.45" size="0.72 0.25 0.01" xyaxes="1 0 0 0 0 1" material="poster_d"/>
      <geom type="box" pos="-0.5 0 0.33" size="0.2 0.3 0.33" material="drawer"/>
      <geom type="box" pos="0.15 0.2 0.98" size="0.27 0.17 0.02" xyaxes="1 0 0 0 0 1" material="screen"/>
    </body>
    <body name="desk_n3" pos="1.2 4.55 0">
      <geom type="box" pos="0 0 0.74" size="0.8 0.4 0.02" material="desk_top"/>
      <geom class="desk_leg" pos="0.75 0.35 0.36"/> <geom class="desk_leg" pos="-0.75 0.35 0.36"/>
      <geom class="desk_leg" pos="0.75 -0.35 0.36"/> <geom class="desk_leg" pos="-0.75 -0.35 0.36"/>
      <geom type="box" pos="0 0.37 0.45" size="0.72 0.25 0.01" xyaxes="1 0 0 0 0 1" material="poster_a"/>
      <geom type="box" pos="0.5 0 0.33" size="0.2 0.3 0.33" material="drawer"/>
      <geom type="box" pos="-0.2 0.2 0.98" size="0.27 0.17 0.02" xyaxes="1 0 0 0 0 1" material="screen"/>
      <geom class="box" pos="0.45 -0.05 0.88" size="0.12 0.12 0.12"/>
    </body>
    <body name="desk_n4" pos="3.8 4.55 0">
      <geom type="box" pos="0 0 0.74" size="0.8 0.4 0.02" material="desk_top"/>
      <geom class="desk_leg" pos="0.75 0.35 0.36"/> <geom class="desk_leg" pos="-0.75 0.35 0.36"/>
      <geom class="desk_leg" pos="0.75 -0.35 0.36"/> <geom class="desk_leg" pos="-0.75 -0.35 0.36"/>
      <geom type="box" pos="0 0.37 0.45" size="0.72 0.25 0.01" xyaxes="1 0 0 0 0 1" material="poster_c"/>
      <geom type="box" pos="-0.5 0 0.33" size="0.2 0.3 0.33" material="drawer"/>
      <geom type="box" pos="0.1 0.2 0.98" size="0.27 0.17 0.02" xyaxes="1 0 0 0 0 1" material="screen"/>
    </body>

    <!-- desks along the east wall (rotated: back edge at +x) -->
    <body name="desk_e1" pos="5.55 -1.8 0" euler="0 0 -90">
      <geom type="box" pos="0 0 0.74" size="0.8 0.4 0.02" material="desk_top"/>
      <geom class="desk_leg" pos="0.75 0.35 0.36"/> <geom class="desk_leg" pos="-0.75 0.35 0.36"/>
      <geom class="desk_leg" pos="0.75 -0.35 0.36"/> <geom class="desk_leg" pos="-0.75 -0.35 0.36"/>
      <geom type="box" pos="0 0.37 0.45" size="0.72 0.25 0.01" xyaxes="1 0 0 0 0 1" material="poster_a"/>
      <geom type="box" pos="0.5 0 0.33" size="0.2 0.3 0.33" material="drawer"/>
      <geom type="box" pos="-0.1 0.2 0.98" size="0.27 0.17 0.02" xyaxes="1 0 0 0 0 1" material="screen"/>
    </body>
    <body name="desk_e2" pos="5.55 1.9 0" euler="0 0 -90">
      <geom type="box" pos="0 0 0.74" size="0.8 0.4 0.02" material="desk_top"/>
      <geom class="desk_leg" pos="0.75 0.35 0.36"/> <geom class="desk_leg" pos="-0.75 0.35 0.36"/>
      <geom class="desk_leg" pos="0.75 -0.35 0.36"/> <geom class="desk_leg" pos="-0.75 -0.35 0.36"/>
      <geom type="box" pos="0 0.37 0.45" size="0.72 0.25 0.01" xyaxes="1 0 0 0 0 1" material="poster_b"/>
      <geom type="box" pos="-0.5 0 0.33" size="0.2 0.3 0.33" material="drawer"/>
      <geom type="box" pos="0.1 0.2 0.98" size="0.27 0.17 0.02" xyaxes="1 0 0 0 0 1" material="screen"/>
      <geom class="box" pos="0.5 0 0.9" size="0.14 0.14 0.14"/>
    </body>

    <!-- book shelves along the west wall (front faces +x) -->
    <body name="shelves_w" pos="-5.78 0 0.9">
      <geom type="box" pos="0 -3.0 0" size="0.8 0.9 0.2" xyaxes="0 1 0 0 0 1" material="books"/>
      <geom type="box" pos="0 -1.2 0" size="0.8 0.9 0.2" xyaxes="0 1 0 0 0 1" material="books"/>
      <geom type="box" pos="0 1.2 0" size="0.8 0.9 0.2" xyaxes="0 -1 0 0 0 1" material="books"/>
      <geom type="box" pos="0 3.0 0" size="0.8 0.9 0.2" xyaxes="0 1 0 0 0 1" material="books"/>
    </body>

    <!-- boxes stacked along the south wall, a shelf of boxes in the south-east corner -->
    <body name="boxes_s" pos="0 -4.6 0">
      <geom class="box" pos="-4.8 0 0.3" size="0.3 0.3 0.3"/>
      <geom class="box" pos="-4.75 0.05 0.8" size="0.2 0.2 0.2" euler="0 0 20"/>
      <geom class="box" pos="-4.1 0.05 0.25" size="0.25 0.25 0.25" euler="0 0 -10"/>
      <geom class="box" pos="-2.3 0 0.35" size="0.35 0.3 0.35"/>
      <geom class="box" pos="-0.2 0.05 0.2" size="0.2 0.2 0.2" euler="0 0 35"/>
      <geom class="box" pos="0.3 0 0.3" size="0.3 0.3 0.3"/>
      <geom class="box" pos="0.3 0 0.82" size="0.22 0.22 0.22" euler="0 0 -15"/>
      <geom class="box" pos="2.5 0 0.25" size="0.25 0.3 0.25"/>
      <geom class="box" pos="4.9 0.05 0.3" size="0.3 0.3 0.3"/>
      <geom class="box" pos="4.3 0.1 0.18" size="0.18 0.18 0.18" euler="0 0 25"/>
    </body>
    <body name="shelf_se" pos="5.75 -3.6 0">
      <geom type="box" pos="0 0 0.03" size="0.22 0.6 0.03" material="metal"/>
      <geom type="box" pos="0 0 0.75" size="0.22 0.6 0.02" material="metal"/>
      <geom type="box" pos="0 0 1.45" size="0.22 0.6 0.02" material="metal"/>
      <geom type="box" pos="0 0.58 0.75" size="0.22 0.02 0.75" material="metal"/>
      <geom type="box" pos="0 -0.58 0.75" size="0.22 0.02 0.75" material="metal"/>
      <geom class="box" pos="0 -0.3 0.26" size="0.2 0.2 0.2"/>
      <geom class="box" pos="0 0.28 0.22" size="0.16 0.22 0.16"/>
      <geom class="box" pos="0 0 0.94" size="0.18 0.3 0.17"/>
    </body>

    <!-- plants in the corners -->
    <body name="plant_nw" pos="-5.5 4.5 0">
      <geom type="cylinder" pos="0 0 0.2" size="0.18 0.2" rgba="0.65 0.3 0.15 1"/>
      <geom type="sphere" pos="0 0 0.7" size="0.35" material="foliage" contype="0" conaffinity="0"/>
    </body>
    <body name="plant_ne" pos="5.5 4.5 0">
      <geom type="cylinder" pos="0 0 0.2" size="0.18 0.2" rgba="0.2 0.25 0.3 1"/>
      <geom type="sphere" pos="0 0 0.75" size="0.4" material="foliage" contype="0" conaffinity="0"/>
    </body>
    <body name="plant_sw" pos="-5.5 -4.5 0">
      <geom type="cylinder" pos="0 0 0.2" size="0.18 0.2" rgba="0.65 0.3 0.15 1"/>
      <geom type="sphere" pos="0 0 0.65" size="0.3" material="foliage" contype="0" conaffinity="0"/>
    </body>

    <!-- four columns inside the loop, each face a textured panel (plus a poster at eye level) -->
    <body name="column_ne" pos="1.75 1.25 0">
      <geom class="column_face" pos="0.19 0 1.5" xyaxes="0 1 0 0 0 1"/>
      <geom class="column_face" pos="-0.19 0 1.5" xyaxes="0 1 0 0 0 1" material="brick"/>
      <geom class="column_face" pos="0 0.19 1.5" xyaxes="1 0 0 0 0 1" material="brick"/>
      <geom class="column_face" pos="0 -0.19 1.5" xyaxes="1 0 0 0 0 1"/>
      <geom class="poster" pos="0 -0.205 0.55" size="0.17 0.25 0.004" xyaxes="1 0 0 0 0 1" material="poster_a"/>
      <geom class="poster" pos="0.205 0 0.55" size="0.17 0.25 0.004" xyaxes="0 1 0 0 0 1" material="poster_c"/>
    </body>
    <body name="column_nw" pos="-1.75 1.25 0">
      <geom class="column_face" pos="0.19 0 1.5" xyaxes="0 1 0 0 0 1" material="wood_wall"/>
      <geom class="column_face" pos="-0.19 0 1.5" xyaxes="0 1 0 0 0 1"/>
      <geom class="column_face" pos="0 0.19 1.5" xyaxes="1 0 0 0 0 1"/>
      <geom class="column_face" pos="0 -0.19 1.5" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
      <geom class="poster" pos="-0.205 0 0.6" size="0.17 0.25 0.004" xyaxes="0 1 0 0 0 1" material="poster_b"/>
      <geom class="poster" pos="0 0.205 0.6" size="0.17 0.25 0.004" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    </body>
    <body name="column_se" pos="1.75 -1.25 0">
      <geom class="column_face" pos="0.19 0 1.5" xyaxes="0 1 0 0 0 1" material="brick"/>
      <geom class="column_face" pos="-0.19 0 1.5" xyaxes="0 1 0 0 0 1"/>
      <geom class="column_face" pos="0 0.19 1.5" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
      <geom class="column_face" pos="0 -0.19 1.5" xyaxes="1 0 0 0 0 1" material="brick"/>
      <geom class="poster" pos="0 0.205 0.5" size="0.17 0.25 0.004" xyaxes="1 0 0 0 0 1" material="poster_c"/>
      <geom class="poster" pos="-0.205 0 0.5" size="0.17 0.25 0.004" xyaxes="0 1 0 0 0 1" material="poster_a"/>
    </body>
    <body name="column_sw" pos="-1.75 -1.25 0">
      <geom class="column_face" pos="0.19 0 1.5" xyaxes="0 1 0 0 0 1"/>
      <geom class="column_face" pos="-0.19 0 1.5" xyaxes="0 1 0 0 0 1" material="wood_wall"/>
      <geom class="column_face" pos="0 0.19 1.5" xyaxes="1 0 0 0 0 1" material="brick"/>
      <geom class="column_face" pos="0 -0.19 1.5" xyaxes="1 0 0 0 0 1"/>
      <geom class="poster" pos="0.205 0 0.55" size="0.17 0.25 0.004" xyaxes="0 1 0 0 0 1" material="poster_d"/>
      <geom class="poster" pos="0 -0.205 0.55" size="0.17 0.25 0.004" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    </body>
  </worldbody>
</mujoco>
