<!--
  Bumpy road (Ground-Fusion "Roughroad" sequences: a rough surface shakes the robot).
  Road: x in [-2, 34] m, y in [-2.5, 2.5] m between textured building walls (3.5 m high,
  panels and posters), no ceiling drawn. Bumps from x = 1.5 to 32: rounded ridges across the
  road (capsules sunk into the floor; 8-25 mm proud, radius 30-60 mm, yawed up to +-30 deg so
  the two wheels hit them at different times and the robot rolls as well as pitches),
  every 0.5-1.3 m, and scattered pebbles (spheres 5-15 mm proud). Collision friction 1.0.
  The robot (not in this file) starts at the origin facing +x; drive along |y| < 1.2.

  Rendering as in office.xml: no shadows, no MSAA, statistic extent 10 (znear 1.5 cm,
  zfar 30 m). Camera "test_cam" for tests: 0.3 m high at the origin looking +x, fovy 43.
-->
<mujoco model="gf_rough">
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
    <geom name="floor" type="plane" pos="16 0 0" size="18 2.5 0.1" material="asphalt"/>
    <geom name="bump_0" type="capsule" fromto="0.741 -1.600 -0.0189 2.259 1.600 -0.0189" size="0.0325" material="bump"/>
    <geom name="bump_1" type="capsule" fromto="2.531 -1.600 -0.0267 1.929 1.600 -0.0267" size="0.0353" material="bump"/>
    <geom name="bump_2" type="capsule" fromto="3.480 -1.600 -0.0392 3.455 1.600 -0.0392" size="0.0535" material="bump"/>
    <geom name="bump_3" type="capsule" fromto="4.003 -1.600 -0.0166 4.740 1.600 -0.0166" size="0.0382" material="bump"/>
    <geom name="bump_4" type="capsule" fromto="5.389 -1.600 -0.0441 4.535 1.600 -0.0441" size="0.0598" material="bump"/>
    <geom name="bump_5" type="capsule" fromto="4.884 -1.600 -0.0178 6.429 1.600 -0.0178" size="0.0355" material="bump"/>
    <geom name="bump_6" type="capsule" fromto="5.892 -1.600 -0.0274 6.581 1.600 -0.0274" size="0.0372" material="bump"/>
    <geom name="bump_7" type="capsule" fromto="6.628 -1.600 -0.0354 7.228 1.600 -0.0354" size="0.0526" material="bump"/>
    <geom name="bump_8" type="capsule" fromto="7.797 -1.600 -0.0256 8.504 1.600 -0.0256" size="0.0421" material="bump"/>
    <geom name="bump_9" type="capsule" fromto="9.527 -1.600 -0.0264 8.957 1.600 -0.0264" size="0.0469" material="bump"/>
    <geom name="bump_10" type="capsule" fromto="10.431 -1.600 -0.0340 10.187 1.600 -0.0340" size="0.0507" material="bump"/>
    <geom name="bump_11" type="capsule" fromto="10.693 -1.600 -0.0299 11.711 1.600 -0.0299" size="0.0533" material="bump"/>
    <geom name="bump_12" type="capsule" fromto="12.390 -1.600 -0.0292 11.961 1.600 -0.0292" size="0.0441" material="bump"/>
    <geom name="bump_13" type="capsule" fromto="12.913 -1.600 -0.0386 12.851 1.600 -0.0386" size="0.0510" material="bump"/>
    <geom name="bump_14" type="capsule" fromto="14.160 -1.600 -0.0354 13.400 1.600 -0.0354" size="0.0466" material="bump"/>
    <geom name="bump_15" type="capsule" fromto="14.164 -1.600 -0.0099 15.405 1.600 -0.0099" size="0.0329" material="bump"/>
    <geom name="bump_16" type="capsule" fromto="16.779 -1.600 -0.0173 14.995 1.600 -0.0173" size="0.0359" material="bump"/>
    <geom name="bump_17" type="capsule" fromto="15.726 -1.600 -0.0348 17.336 1.600 -0.0348" size="0.0571" material="bump"/>
    <geom name="bump_18" type="capsule" fromto="17.337 -1.600 -0.0276 17.862 1.600 -0.0276" size="0.0421" material="bump"/>
    <geom name="bump_19" type="capsule" fromto="18.632 -1.600 -0.0387 17.854 1.600 -0.0387" size="0.0565" material="bump"/>
    <geom name="bump_20" type="capsule" fromto="18.300 -1.600 -0.0286 19.671 1.600 -0.0286" size="0.0447" material="bump"/>
    <geom name="bump_21" type="capsule" fromto="19.350 -1.600 -0.0241 20.089 1.600 -0.0241" size="0.0471" material="bump"/>
    <geom name="bump_22" type="capsule" fromto="20.185 -1.600 -0.0242 20.535 1.600 -0.0242" size="0.0373" material="bump"/>
    <geom name="bump_23" type="capsule" fromto="20.671 -1.600 -0.0168 21.872 1.600 -0.0168" size="0.0356" material="bump"/>
    <geom name="bump_24" type="capsule" fromto="22.743 -1.600 -0.0183 21.914 1.600 -0.0183" size="0.0334" material="bump"/>
    <geom name="bump_25" type="capsule" fromto="23.672 -1.600 -0.0170 23.179 1.600 -0.0170" size="0.0328" material="bump"/>
    <geom name="bump_26" type="capsule" fromto="24.626 -1.600 -0.0397 24.279 1.600 -0.0397" size="0.0486" material="bump"/>
    <geom name="bump_27" type="capsule" fromto="24.445 -1.600 -0.0181 25.608 1.600 -0.0181" size="0.0422" material="bump"/>
    <geom name="bump_28" type="capsule" fromto="26.230 -1.600 -0.0265 25.925 1.600 -0.0265" size="0.0400" material="bump"/>
    <geom name="bump_29" type="capsule" fromto="27.046 -1.600 -0.0350 26.169 1.600 -0.0350" size="0.0526" material="bump"/>
    <geom name="bump_30" type="capsule" fromto="27.498 -1.600 -0.0306 26.758 1.600 -0.0306" size="0.0474" material="bump"/>
    <geom name="bump_31" type="capsule" fromto="28.284 -1.600 -0.0346 28.103 1.600 -0.0346" size="0.0459" material="bump"/>
    <geom name="bump_32" type="capsule" fromto="29.756 -1.600 -0.0248 28.429 1.600 -0.0248" size="0.0470" material="bump"/>
    <geom name="bump_33" type="capsule" fromto="30.254 -1.600 -0.0481 29.784 1.600 -0.0481" size="0.0599" material="bump"/>
    <geom name="bump_34" type="capsule" fromto="31.247 -1.600 -0.0261 30.682 1.600 -0.0261" size="0.0419" material="bump"/>
    <geom name="bump_35" type="capsule" fromto="32.001 -1.600 -0.0306 31.981 1.600 -0.0306" size="0.0517" material="bump"/>
    <geom name="pebble_0" type="sphere" pos="30.903 -1.265 -0.0210" size="0.0294" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_1" type="sphere" pos="31.117 -0.832 -0.0216" size="0.0336" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_2" type="sphere" pos="4.782 0.746 -0.0232" size="0.0355" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_3" type="sphere" pos="12.849 0.703 -0.0222" size="0.0361" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_4" type="sphere" pos="4.818 -0.269 -0.0297" size="0.0368" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_5" type="sphere" pos="10.133 0.100 -0.0146" size="0.0273" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_6" type="sphere" pos="8.685 -0.871 -0.0218" size="0.0323" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_7" type="sphere" pos="24.923 1.137 -0.0172" size="0.0258" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_8" type="sphere" pos="21.751 -0.284 -0.0279" size="0.0352" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_9" type="sphere" pos="13.077 -1.233 -0.0065" size="0.0211" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_10" type="sphere" pos="29.524 -0.969 -0.0228" size="0.0364" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_11" type="sphere" pos="16.601 -0.262 -0.0276" size="0.0387" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_12" type="sphere" pos="9.375 0.485 -0.0290" size="0.0395" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_13" type="sphere" pos="9.021 -0.303 -0.0249" size="0.0322" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_14" type="sphere" pos="22.716 -0.728 -0.0331" size="0.0399" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_15" type="sphere" pos="28.177 0.766 -0.0258" size="0.0347" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_16" type="sphere" pos="15.950 1.100 -0.0295" size="0.0393" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_17" type="sphere" pos="31.938 0.198 -0.0150" size="0.0244" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_18" type="sphere" pos="4.781 1.111 -0.0122" size="0.0272" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_19" type="sphere" pos="28.084 0.849 -0.0239" size="0.0357" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_20" type="sphere" pos="11.621 0.361 -0.0322" size="0.0380" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_21" type="sphere" pos="30.297 -0.886 -0.0271" size="0.0333" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_22" type="sphere" pos="19.393 -1.244 -0.0124" size="0.0256" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_23" type="sphere" pos="31.291 -0.052 -0.0274" size="0.0362" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_24" type="sphere" pos="24.391 -0.595 -0.0120" size="0.0211" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_25" type="sphere" pos="2.248 -0.225 -0.0199" size="0.0340" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_26" type="sphere" pos="23.754 -1.120 -0.0243" size="0.0295" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_27" type="sphere" pos="24.691 -1.257 -0.0151" size="0.0282" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_28" type="sphere" pos="6.373 -1.255 -0.0293" size="0.0366" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_29" type="sphere" pos="10.673 -0.904 -0.0279" size="0.0377" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_30" type="sphere" pos="29.650 -0.998 -0.0151" size="0.0287" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_31" type="sphere" pos="16.855 -1.066 -0.0272" size="0.0361" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_32" type="sphere" pos="21.549 0.078 -0.0148" size="0.0272" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_33" type="sphere" pos="17.091 0.271 -0.0107" size="0.0246" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_34" type="sphere" pos="27.356 -0.125 -0.0307" size="0.0397" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_35" type="sphere" pos="19.010 -0.722 -0.0239" size="0.0342" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_36" type="sphere" pos="28.969 -0.371 -0.0244" size="0.0382" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_37" type="sphere" pos="23.507 1.066 -0.0112" size="0.0229" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_38" type="sphere" pos="20.254 -0.818 -0.0167" size="0.0311" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_39" type="sphere" pos="30.348 0.683 -0.0289" size="0.0380" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_40" type="sphere" pos="24.373 -1.280 -0.0278" size="0.0378" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_41" type="sphere" pos="6.187 -0.162 -0.0212" size="0.0284" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_42" type="sphere" pos="9.198 -0.917 -0.0167" size="0.0219" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_43" type="sphere" pos="19.305 0.653 -0.0188" size="0.0250" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_44" type="sphere" pos="22.104 0.814 -0.0250" size="0.0316" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_45" type="sphere" pos="4.537 -1.039 -0.0164" size="0.0304" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_46" type="sphere" pos="11.496 -1.245 -0.0181" size="0.0251" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_47" type="sphere" pos="9.941 -0.817 -0.0280" size="0.0365" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_48" type="sphere" pos="8.456 1.269 -0.0297" size="0.0349" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_49" type="sphere" pos="10.462 0.966 -0.0219" size="0.0325" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_50" type="sphere" pos="3.177 -0.560 -0.0212" size="0.0355" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_51" type="sphere" pos="8.494 -0.522 -0.0131" size="0.0201" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_52" type="sphere" pos="14.086 -0.277 -0.0334" size="0.0388" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_53" type="sphere" pos="9.405 0.138 -0.0224" size="0.0327" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_54" type="sphere" pos="27.697 -1.058 -0.0140" size="0.0242" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_55" type="sphere" pos="4.600 -0.129 -0.0171" size="0.0306" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_56" type="sphere" pos="11.151 0.510 -0.0063" size="0.0203" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_57" type="sphere" pos="10.652 0.793 -0.0296" size="0.0364" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_58" type="sphere" pos="12.855 -0.232 -0.0118" size="0.0257" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_59" type="sphere" pos="7.895 -0.408 -0.0235" size="0.0285" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_60" type="sphere" pos="21.247 1.068 -0.0289" size="0.0380" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_61" type="sphere" pos="28.819 -0.978 -0.0305" size="0.0379" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_62" type="sphere" pos="9.168 -1.277 -0.0182" size="0.0295" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_63" type="sphere" pos="2.700 0.995 -0.0222" size="0.0273" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_64" type="sphere" pos="24.958 -1.175 -0.0148" size="0.0253" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_65" type="sphere" pos="1.978 0.063 -0.0199" size="0.0297" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_66" type="sphere" pos="7.726 0.334 -0.0154" size="0.0237" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_67" type="sphere" pos="22.436 0.900 -0.0200" size="0.0310" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_68" type="sphere" pos="8.287 -1.286 -0.0204" size="0.0351" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_69" type="sphere" pos="20.422 -0.023 -0.0260" size="0.0327" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_70" type="sphere" pos="27.096 0.099 -0.0253" size="0.0326" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_71" type="sphere" pos="27.075 -0.719 -0.0237" size="0.0366" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_72" type="sphere" pos="13.826 0.453 -0.0121" size="0.0212" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_73" type="sphere" pos="21.548 -1.216 -0.0211" size="0.0358" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_74" type="sphere" pos="16.378 -1.082 -0.0192" size="0.0326" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_75" type="sphere" pos="14.152 0.314 -0.0263" size="0.0390" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_76" type="sphere" pos="24.140 0.243 -0.0190" size="0.0289" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_77" type="sphere" pos="29.917 0.517 -0.0219" size="0.0297" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_78" type="sphere" pos="13.823 1.225 -0.0218" size="0.0351" rgba="0.5 0.48 0.45 1"/>
    <geom name="pebble_79" type="sphere" pos="22.505 0.928 -0.0302" size="0.0388" rgba="0.5 0.48 0.45 1"/>
    <geom name="wall_s0" type="box" pos="0.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="-0.70 -2.490 0.55" size="0.33 0.38 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_s1" type="box" pos="4.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="3.50 -2.490 1.47" size="0.28 0.30 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom class="poster" pos="4.78 -2.490 1.41" size="0.54 0.35 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_s2" type="box" pos="8.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="9.06 -2.490 0.79" size="0.50 0.35 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="6.94 -2.490 1.27" size="0.32 0.37 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_s3" type="box" pos="12.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="12.02 -2.490 0.64" size="0.59 0.33 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom class="poster" pos="13.14 -2.490 1.02" size="0.27 0.36 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_s4" type="box" pos="16.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="16.58 -2.490 0.87" size="0.50 0.26 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_s5" type="box" pos="20.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="20.08 -2.490 1.49" size="0.53 0.49 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom class="poster" pos="20.63 -2.490 0.63" size="0.28 0.34 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_s6" type="box" pos="24.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="24.10 -2.490 0.61" size="0.37 0.31 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_s7" type="box" pos="28.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="29.03 -2.490 1.53" size="0.43 0.37 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom class="poster" pos="28.76 -2.490 0.58" size="0.59 0.47 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_s8" type="box" pos="32.000 -2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="31.25 -2.490 1.29" size="0.55 0.25 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom class="poster" pos="32.68 -2.490 0.66" size="0.33 0.30 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_n0" type="box" pos="0.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="1.18 2.490 0.73" size="0.40 0.30 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom class="poster" pos="-0.06 2.490 1.23" size="0.35 0.44 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_n1" type="box" pos="4.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="4.38 2.490 1.53" size="0.42 0.44 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_n2" type="box" pos="8.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="8.27 2.490 1.04" size="0.39 0.23 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom class="poster" pos="9.00 2.490 0.68" size="0.48 0.41 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_n3" type="box" pos="12.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="12.05 2.490 1.23" size="0.35 0.26 0.005" xyaxes="1 0 0 0 0 1" material="poster_b"/>
    <geom name="wall_n4" type="box" pos="16.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="17.08 2.490 0.66" size="0.42 0.41 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom name="wall_n5" type="box" pos="20.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="18.90 2.490 0.64" size="0.26 0.28 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom class="poster" pos="18.96 2.490 0.76" size="0.36 0.39 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_n6" type="box" pos="24.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="brick"/>
    <geom class="poster" pos="24.65 2.490 0.87" size="0.54 0.46 0.005" xyaxes="1 0 0 0 0 1" material="poster_d"/>
    <geom name="wall_n7" type="box" pos="28.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="28.29 2.490 0.63" size="0.48 0.47 0.005" xyaxes="1 0 0 0 0 1" material="poster_a"/>
    <geom class="poster" pos="28.66 2.490 0.81" size="0.51 0.43 0.005" xyaxes="1 0 0 0 0 1" material="books"/>
    <geom name="wall_n8" type="box" pos="32.000 2.550 1.750" size="2.000 1.750 0.05" xyaxes="1 0 0 0 0 1" material="plaster_warm"/>
    <geom class="poster" pos="33.13 2.490 0.74" size="0.29 0.40 0.005" xyaxes="1 0 0 0 0 1" material="poster_c"/>
    <geom name="wall_w0" type="box" pos="-2.050 0.000 1.750" size="2.500 1.750 0.05" xyaxes="0 1 0 0 0 1" material="wood_wall"/>
    <geom class="poster" pos="-1.990 -0.15 0.98" size="0.50 0.50 0.005" xyaxes="0 1 0 0 0 1" material="poster_a"/>
    <geom name="wall_e0" type="box" pos="34.050 0.000 1.750" size="2.500 1.750 0.05" xyaxes="0 1 0 0 0 1" material="plaster"/>
    <geom class="poster" pos="33.990 1.57 1.43" size="0.29 0.45 0.005" xyaxes="0 1 0 0 0 1" material="poster_a"/>
  </worldbody>
</mujoco>
