<!--
  Campus (outdoor, GNSS scenarios). World frame: x = east, y = north, z = up, origin on the
  ground at the geodetic origin below (WGS-84 lat deg, lon deg, ellipsoidal height m; an open
  high plain near the IGS station ELKO, Nevada, whose broadcast ephemeris assets/gnss ships).

  Drivable, all on the flat ground (no obstacles on these paths, >= 3 m clearance):
    - open-sky lawn: the rectangle loop (0,0) -> (48,0) -> (48,30) -> (0,30) -> (0,0), 156 m.
      The nearest buildings are >= 25 m away and <= 16 m tall (they mask < 32 deg only in
      their own azimuths).
    - tree avenue: y = -20 from x = -3 to 48, under 18 trees (trunks at y = -16.5 and -23.5,
      every 5 m from x = 0 to 40; crowns = ellipsoids 8 m wide, 5.2 m tall, bottom at 2.9 m).
      Crowns are NLOS material (geom names tree_crown_*: signals pass attenuated and delayed),
      trunks block. Reach it along x = -3 or x = 45 from the lawn (x = 0 .. 40 has trunks).
    - hall (drive-in building): x in [70, 86], y in [-8, 8], walls and roof 4 m high block every
      satellite; a 4 m wide door in the west wall, y in [-2, 2]. Enter along y = 0 from x < 65.
  Buildings: west block x in [-43, -27], y in [0, 30], 16 m; north block x in [2, 42],
  y in [56, 68], 12 m.

  Rendering: no shadows, no MSAA; statistic extent 20 pins the clip planes (znear 2 cm,
  zfar 200 m). Textures relative to this file's directory.
-->
<mujoco model="gf_campus">
  <compiler texturedir="../textures/"/>
  <statistic extent="20" center="20 10 1"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0" offsamples="0"/>
    <map znear="0.001" zfar="10"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
  </visual>
  <custom>
    <numeric name="geodetic_origin" data="40.8324 -115.7631 1600"/>
  </custom>

  <asset>
    <texture name="tiles" type="2d" file="tiles.png"/>
    <texture name="brick" type="2d" file="brick.png"/>
    <texture name="plaster" type="2d" file="plaster.png"/>
    <texture name="wood" type="2d" file="wood.png"/>
    <material name="ground" texture="tiles" texrepeat="120 120"/>
    <material name="brick" texture="brick" texrepeat="6 3"/>
    <material name="plaster" texture="plaster" texrepeat="4 2"/>
    <material name="bark" texture="wood" texrepeat="1 2"/>
    <material name="leaves" rgba="0.2 0.45 0.15 1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 50" dir="0.3 0.2 -1" directional="true" castshadow="false"/>
    <geom name="floor" type="plane" size="100 100 0.1" material="ground" friction="1.0 0.005 0.0001"/>

    <!-- buildings (block GNSS) -->
    <geom name="bldg_west" type="box" pos="-35 15 8" size="8 15 8" material="brick"/>
    <geom name="bldg_north" type="box" pos="22 62 6" size="20 6 6" material="plaster"/>

    <!-- hall: walls 0.3 m thick, 4 m high, roof on top; door y in [-2, 2] in the west wall -->
    <geom name="hall_wall_w1" type="box" pos="70 -5 2" size="0.15 3 2" material="brick"/>
    <geom name="hall_wall_w2" type="box" pos="70 5 2" size="0.15 3 2" material="brick"/>
    <geom name="hall_lintel" type="box" pos="70 0 3.5" size="0.15 2 0.5" material="brick"/>
    <geom name="hall_wall_e" type="box" pos="86 0 2" size="0.15 8 2" material="brick"/>
    <geom name="hall_wall_s" type="box" pos="78 -8 2" size="8 0.15 2" material="plaster"/>
    <geom name="hall_wall_n" type="box" pos="78 8 2" size="8 0.15 2" material="plaster"/>
    <geom name="hall_roof" type="box" pos="78 0 4.15" size="8.2 8.2 0.15" material="plaster"/>

    <!-- tree avenue along y = -20 -->
    <body name="tree_0" pos="0 -16.5 0">
      <geom name="tree_trunk_0" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_0" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_1" pos="0 -23.5 0">
      <geom name="tree_trunk_1" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_1" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_2" pos="5 -16.5 0">
      <geom name="tree_trunk_2" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_2" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_3" pos="5 -23.5 0">
      <geom name="tree_trunk_3" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_3" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_4" pos="10 -16.5 0">
      <geom name="tree_trunk_4" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_4" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_5" pos="10 -23.5 0">
      <geom name="tree_trunk_5" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_5" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_6" pos="15 -16.5 0">
      <geom name="tree_trunk_6" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_6" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_7" pos="15 -23.5 0">
      <geom name="tree_trunk_7" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_7" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_8" pos="20 -16.5 0">
      <geom name="tree_trunk_8" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_8" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_9" pos="20 -23.5 0">
      <geom name="tree_trunk_9" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_9" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_10" pos="25 -16.5 0">
      <geom name="tree_trunk_10" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_10" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_11" pos="25 -23.5 0">
      <geom name="tree_trunk_11" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_11" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_12" pos="30 -16.5 0">
      <geom name="tree_trunk_12" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_12" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_13" pos="30 -23.5 0">
      <geom name="tree_trunk_13" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_13" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_14" pos="35 -16.5 0">
      <geom name="tree_trunk_14" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_14" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_15" pos="35 -23.5 0">
      <geom name="tree_trunk_15" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_15" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_16" pos="40 -16.5 0">
      <geom name="tree_trunk_16" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_16" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
    <body name="tree_17" pos="40 -23.5 0">
      <geom name="tree_trunk_17" type="cylinder" fromto="0 0 0 0 0 3.6" size="0.25" material="bark"/>
      <geom name="tree_crown_17" type="ellipsoid" pos="0 0 5.5" size="4 4 2.6" material="leaves" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
