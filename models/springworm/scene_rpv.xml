<mujoco model="springworm_rpv">
  <compiler angle="radian"/>

  <option timestep="0.001" impratio="10" integrator="discrete" cone="elliptic" iterations="50"/>

  <size nuser_geom="1"/>

  <statistic extent="1" center="0.522531 0.0755 2.04146"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
    <headlight ambient="0 0 0" diffuse="0 0 0" specular="0 0 0"/>
  </visual>

  <default>
    <default class="worm/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="auto" name="steel" builtin="checker" rgb1="0.46 0.49 0.53" rgb2="0.4 0.43 0.47" width="256" height="256"/>
    <material name="steel" texture="steel" texrepeat="20 20"/>
  </asset>

  <worldbody>
    <geom name="head" size="2.178" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" material="steel" user="0.459137"/>
    <geom name="nozzle_0_2" size="0.051 0.167858" pos="-0.906 -0.302 2.0896" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_0_2_0" size="0.006 0.0147588" pos="-0.852818 -0.28775 1.98327" quat="0.696836 0.692791 0.185633 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_1" size="0.006 0.0150918" pos="-0.867068 -0.263068 1.98052" quat="0.778075 0.444184 0.444184 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_2" size="0.006 0.0159126" pos="-0.89175 -0.248818 1.97137" quat="0.829096 0.144707 0.540055 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_3" size="0.006 0.0164079" pos="-0.92025 -0.248818 1.95822" quat="0.847851 -0.137235 0.512167 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_4" size="0.006 0.0161133" pos="-0.944932 -0.263068 1.94456" quat="0.83731 -0.386595 0.386595 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_5" size="0.006 0.0152889" pos="-0.959182 -0.28775 1.93407" quat="0.794521 -0.586546 0.157165 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_6" size="0.006 0.0147592" pos="-0.959182 -0.31625 1.92962" quat="0.71751 -0.672814 -0.18028 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_7" size="0.006 0.0151087" pos="-0.944932 -0.340932 1.93244" quat="0.626177 -0.551318 -0.551318 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_8" size="0.006 0.0159469" pos="-0.92025 -0.355182 1.94176" quat="0.556912 -0.214968 -0.80227 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_9" size="0.006 0.0164131" pos="-0.89175 -0.355182 1.955" quat="0.529959 0.219485 -0.819128 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_10" size="0.006 0.0160816" pos="-0.867068 -0.340932 1.9686" quat="0.548612 0.591196 -0.591196 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_2_11" size="0.006 0.0152653" pos="-0.852818 -0.31625 1.97892" quat="0.609519 0.765758 -0.205184 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_0_3" size="0.051 0.167066" pos="-0.906 0 2.11355" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_0_3_0" size="0.006 0.0148533" pos="-0.852818 0.01425 2.00399" quat="0.747067 0.642098 0.17205 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_1" size="0.006 0.0154928" pos="-0.867068 0.0389317 1.99753" quat="0.807897 0.416715 0.416715 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_2" size="0.006 0.0161211" pos="-0.89175 0.0531817 1.9863" quat="0.837611 0.141384 0.527653 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_3" size="0.006 0.0161384" pos="-0.92025 0.0531817 1.97325" quat="0.838276 -0.14112 0.526667 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_4" size="0.006 0.0155193" pos="-0.944932 0.0389317 1.96189" quat="0.809448 -0.415208 0.415208 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_5" size="0.006 0.0148584" pos="-0.959182 0.01425 1.95531" quat="0.748021 -0.641061 0.171772 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_6" size="0.006 0.0148584" pos="-0.959182 -0.01425 1.95531" quat="0.663675 -0.722533 -0.193602 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_7" size="0.006 0.0155193" pos="-0.944932 -0.0389317 1.96189" quat="0.587192 -0.572366 -0.572366 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_8" size="0.006 0.0161384" pos="-0.92025 -0.0531817 1.97325" quat="0.545246 -0.216962 -0.809713 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_9" size="0.006 0.0161211" pos="-0.89175 -0.0531817 1.9863" quat="0.546267 0.21679 -0.80907 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_10" size="0.006 0.0154928" pos="-0.867068 -0.0389317 1.99753" quat="0.589324 0.571269 -0.571269 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_3_11" size="0.006 0.0148533" pos="-0.852818 -0.01425 2.00399" quat="0.664748 0.721612 -0.193355 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_0_4" size="0.051 0.167858" pos="-0.906 0.302 2.0896" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_0_4_0" size="0.006 0.0152653" pos="-0.852818 0.31625 1.97892" quat="0.792771 0.58875 0.157755 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_1" size="0.006 0.0160816" pos="-0.867068 0.340932 1.9686" quat="0.836077 0.387928 0.387928 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_2" size="0.006 0.0164131" pos="-0.89175 0.355182 1.955" quat="0.848023 0.137164 0.511901 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_3" size="0.006 0.0159469" pos="-0.92025 0.355182 1.94176" quat="0.830572 -0.144139 0.537936 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_4" size="0.006 0.0151087" pos="-0.944932 0.340932 1.93244" quat="0.779681 -0.442774 0.442774 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_5" size="0.006 0.0147592" pos="-0.959182 0.31625 1.92962" quat="0.696549 -0.693061 0.185705 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_6" size="0.006 0.0152889" pos="-0.959182 0.28775 1.93407" quat="0.607237 -0.767448 -0.205637 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_7" size="0.006 0.0161133" pos="-0.944932 0.263068 1.94456" quat="0.546728 -0.592068 -0.592068 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_8" size="0.006 0.0164079" pos="-0.92025 0.248818 1.95822" quat="0.530234 -0.21944 -0.818962 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_9" size="0.006 0.0159126" pos="-0.89175 0.248818 1.97137" quat="0.559106 0.214586 -0.800845 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_10" size="0.006 0.0150918" pos="-0.867068 0.263068 1.98052" quat="0.628171 0.550182 -0.550182 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_0_4_11" size="0.006 0.0147588" pos="-0.852818 0.28775 1.98327" quat="0.71723 0.673092 -0.180354 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_1_1" size="0.051 0.16626" pos="-0.604 -0.604 2.13725" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_1_1_0" size="0.006 0.0150779" pos="-0.550818 -0.58975 2.02293" quat="0.629852 0.750249 0.201029 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_1" size="0.006 0.0147527" pos="-0.565068 -0.565068 2.02605" quat="0.707107 0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_2" size="0.006 0.0150779" pos="-0.58975 -0.550818 2.02293" quat="0.776715 0.163018 0.608391 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_3" size="0.006 0.015716" pos="-0.61825 -0.550818 2.0144" quat="0.819976 -0.148148 0.552894 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_4" size="0.006 0.0160385" pos="-0.642932 -0.565068 2.00269" quat="0.834363 -0.389768 0.389768 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_5" size="0.006 0.0157381" pos="-0.657182 -0.58975 1.99092" quat="0.821065 -0.551384 0.147743 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_6" size="0.006 0.0150912" pos="-0.657182 -0.61825 1.98226" quat="0.778018 -0.606835 -0.162601 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_7" size="0.006 0.0147527" pos="-0.642932 -0.642932 1.97908" quat="0.707107 -0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_8" size="0.006 0.0150912" pos="-0.61825 -0.657182 1.98226" quat="0.628242 -0.201366 -0.751508 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_9" size="0.006 0.0157381" pos="-0.58975 -0.657182 1.99092" quat="0.570835 0.212507 -0.793088 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_10" size="0.006 0.0160385" pos="-0.565068 -0.642932 2.00269" quat="0.551215 0.589984 -0.589984 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_1_11" size="0.006 0.015716" pos="-0.550818 -0.61825 2.0144" quat="0.572398 0.792036 -0.212225 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_1_2" size="0.051 0.163666" pos="-0.604 -0.302 2.207" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_1_2_0" size="0.006 0.0147837" pos="-0.550818 -0.28775 2.08741" quat="0.683842 0.704769 0.188842 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_1" size="0.006 0.0148297" pos="-0.565068 -0.263068 2.08685" quat="0.742226 0.473868 0.473868 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_2" size="0.006 0.015181" pos="-0.58975 -0.248818 2.08176" quat="0.786085 0.159981 0.597057 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_3" size="0.006 0.0154854" pos="-0.61825 -0.248818 2.07348" quat="0.807456 -0.152684 0.569826 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_4" size="0.006 0.0154469" pos="-0.642932 -0.263068 2.06419" quat="0.805112 -0.419401 0.419401 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_5" size="0.006 0.0150988" pos="-0.657182 -0.28775 2.0564" quat="0.778743 -0.605967 0.162368 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_6" size="0.006 0.0147848" pos="-0.657182 -0.31625 2.05221" quat="0.730009 -0.66015 -0.176887 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_7" size="0.006 0.0148323" pos="-0.642932 -0.340932 2.05277" quat="0.669526 -0.525231 -0.525231 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_8" size="0.006 0.0151908" pos="-0.61825 -0.355182 2.05793" quat="0.617075 -0.203666 -0.760091 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_9" size="0.006 0.0154904" pos="-0.58975 -0.355182 2.06627" quat="0.58952 0.209062 -0.78023 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_10" size="0.006 0.0154395" pos="-0.565068 -0.340932 2.07555" quat="0.593747 0.568975 -0.568975 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_2_11" size="0.006 0.01509" pos="-0.550818 -0.31625 2.08328" quat="0.628388 0.751393 -0.201335 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_1_3" size="0.051 0.162699" pos="-0.604 0 2.22988" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_1_3_0" size="0.006 0.0147932" pos="-0.550818 0.01425 2.1071" quat="0.732798 0.65726 0.176112 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_1" size="0.006 0.0150538" pos="-0.565068 0.0389317 2.10301" quat="0.774282 0.447486 0.447486 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_2" size="0.006 0.0153136" pos="-0.58975 0.0531817 2.0959" quat="0.796293 0.156562 0.584299 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_3" size="0.006 0.0153179" pos="-0.61825 0.0531817 2.08768" quat="0.796601 -0.156457 0.583907 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_4" size="0.006 0.0150603" pos="-0.642932 0.0389317 2.08052" quat="0.774948 -0.446909 0.446909 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_5" size="0.006 0.0147944" pos="-0.657182 0.01425 2.07638" quat="0.73317 -0.656874 0.176009 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_6" size="0.006 0.0147944" pos="-0.657182 -0.01425 2.07638" quat="0.680046 -0.708187 -0.189758 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_7" size="0.006 0.0150603" pos="-0.642932 -0.0389317 2.08052" quat="0.632025 -0.547971 -0.547971 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_8" size="0.006 0.0153179" pos="-0.61825 -0.0531817 2.08768" quat="0.604505 -0.206176 -0.769458 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_9" size="0.006 0.0153136" pos="-0.58975 -0.0531817 2.0959" quat="0.604911 0.206096 -0.76916 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_10" size="0.006 0.0150538" pos="-0.565068 -0.0389317 2.10301" quat="0.632841 0.5475 -0.5475 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_3_11" size="0.006 0.0147932" pos="-0.550818 -0.01425 2.1071" quat="0.680446 0.707829 -0.189662 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_1_4" size="0.051 0.163666" pos="-0.604 0.302 2.207" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_1_4_0" size="0.006 0.01509" pos="-0.550818 0.31625 2.08328" quat="0.7779 0.606977 0.162639 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_1" size="0.006 0.0154395" pos="-0.565068 0.340932 2.07555" quat="0.804652 0.419842 0.419842 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_2" size="0.006 0.0154904" pos="-0.58975 0.355182 2.06627" quat="0.807754 0.152579 0.569433 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_3" size="0.006 0.0151908" pos="-0.61825 0.355182 2.05793" quat="0.786904 -0.159711 0.596049 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_4" size="0.006 0.0148323" pos="-0.642932 0.340932 2.05277" quat="0.742789 -0.473426 0.473426 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_5" size="0.006 0.0147848" pos="-0.657182 0.31625 2.05221" quat="0.683438 -0.705135 0.18894 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_6" size="0.006 0.0150988" pos="-0.657182 0.28775 2.0564" quat="0.627343 -0.752208 -0.201553 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_7" size="0.006 0.0154469" pos="-0.642932 0.263068 2.06419" quat="0.593123 -0.5693 -0.5693 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_8" size="0.006 0.0154854" pos="-0.61825 0.248818 2.07348" quat="0.589927 -0.208985 -0.779943 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_9" size="0.006 0.015181" pos="-0.58975 0.248818 2.08176" quat="0.618119 0.203454 -0.7593 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_10" size="0.006 0.0148297" pos="-0.565068 0.263068 2.08685" quat="0.67015 0.524833 -0.524833 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_4_11" size="0.006 0.0147837" pos="-0.550818 0.28775 2.08741" quat="0.72963 0.66054 -0.176991 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_1_5" size="0.051 0.16626" pos="-0.604 0.604 2.13725" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_1_5_0" size="0.006 0.015716" pos="-0.550818 0.61825 2.0144" quat="0.819976 0.552894 0.148148 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_1" size="0.006 0.0160385" pos="-0.565068 0.642932 2.00269" quat="0.834363 0.389768 0.389768 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_2" size="0.006 0.0157381" pos="-0.58975 0.657182 1.99092" quat="0.821065 0.147743 0.551384 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_3" size="0.006 0.0150912" pos="-0.61825 0.657182 1.98226" quat="0.778018 -0.162601 0.606835 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_4" size="0.006 0.0147527" pos="-0.642932 0.642932 1.97908" quat="0.707107 -0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_5" size="0.006 0.0150912" pos="-0.657182 0.61825 1.98226" quat="0.628242 -0.751508 0.201366 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_6" size="0.006 0.0157381" pos="-0.657182 0.58975 1.99092" quat="0.570835 -0.793088 -0.212507 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_7" size="0.006 0.0160385" pos="-0.642932 0.565068 2.00269" quat="0.551215 -0.589984 -0.589984 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_8" size="0.006 0.015716" pos="-0.61825 0.550818 2.0144" quat="0.572398 -0.212225 -0.792036 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_9" size="0.006 0.0150779" pos="-0.58975 0.550818 2.02293" quat="0.629852 0.201029 -0.750249 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_10" size="0.006 0.0147527" pos="-0.565068 0.565068 2.02605" quat="0.707107 0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_1_5_11" size="0.006 0.0150779" pos="-0.550818 0.58975 2.02293" quat="0.776715 0.608391 -0.163018 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_2_0" size="0.051 0.167858" pos="-0.302 -0.906 2.0896" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_2_0_0" size="0.006 0.0159126" pos="-0.248818 -0.89175 1.97137" quat="0.559106 0.800845 0.214586 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_1" size="0.006 0.0150918" pos="-0.263068 -0.867068 1.98052" quat="0.628171 0.550182 0.550182 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_2" size="0.006 0.0147588" pos="-0.28775 -0.852818 1.98327" quat="0.71723 0.180354 0.673092 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_3" size="0.006 0.0152653" pos="-0.31625 -0.852818 1.97892" quat="0.792771 -0.157755 0.58875 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_4" size="0.006 0.0160816" pos="-0.340932 -0.867068 1.9686" quat="0.836077 -0.387928 0.387928 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_5" size="0.006 0.0164131" pos="-0.355182 -0.89175 1.955" quat="0.848023 -0.511901 0.137164 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_6" size="0.006 0.0159469" pos="-0.355182 -0.92025 1.94176" quat="0.830572 -0.537936 -0.144139 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_7" size="0.006 0.0151087" pos="-0.340932 -0.944932 1.93244" quat="0.779681 -0.442774 -0.442774 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_8" size="0.006 0.0147592" pos="-0.31625 -0.959182 1.92962" quat="0.696549 -0.185705 -0.693061 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_9" size="0.006 0.0152889" pos="-0.28775 -0.959182 1.93407" quat="0.607237 0.205637 -0.767448 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_10" size="0.006 0.0161133" pos="-0.263068 -0.944932 1.94456" quat="0.546728 0.592068 -0.592068 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_0_11" size="0.006 0.0164079" pos="-0.248818 -0.92025 1.95822" quat="0.530234 0.818962 -0.21944 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_2_1" size="0.051 0.163666" pos="-0.302 -0.604 2.207" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_2_1_0" size="0.006 0.015181" pos="-0.248818 -0.58975 2.08176" quat="0.618119 0.7593 0.203454 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_1" size="0.006 0.0148297" pos="-0.263068 -0.565068 2.08685" quat="0.67015 0.524833 0.524833 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_2" size="0.006 0.0147837" pos="-0.28775 -0.550818 2.08741" quat="0.72963 0.176991 0.66054 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_3" size="0.006 0.01509" pos="-0.31625 -0.550818 2.08328" quat="0.7779 -0.162639 0.606977 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_4" size="0.006 0.0154395" pos="-0.340932 -0.565068 2.07555" quat="0.804652 -0.419842 0.419842 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_5" size="0.006 0.0154904" pos="-0.355182 -0.58975 2.06627" quat="0.807754 -0.569433 0.152579 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_6" size="0.006 0.0151908" pos="-0.355182 -0.61825 2.05793" quat="0.786904 -0.596049 -0.159711 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_7" size="0.006 0.0148323" pos="-0.340932 -0.642932 2.05277" quat="0.742789 -0.473426 -0.473426 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_8" size="0.006 0.0147848" pos="-0.31625 -0.657182 2.05221" quat="0.683438 -0.18894 -0.705135 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_9" size="0.006 0.0150988" pos="-0.28775 -0.657182 2.0564" quat="0.627343 0.201553 -0.752208 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_10" size="0.006 0.0154469" pos="-0.263068 -0.642932 2.06419" quat="0.593123 0.5693 -0.5693 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_1_11" size="0.006 0.0154854" pos="-0.248818 -0.61825 2.07348" quat="0.589927 0.779943 -0.208985 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_2_2" size="0.051 0.160418" pos="-0.302 -0.302 2.2753" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_2_2_0" size="0.006 0.0148257" pos="-0.248818 -0.28775 2.14447" quat="0.671159 0.716053 0.191866 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_1" size="0.006 0.0147527" pos="-0.263068 -0.263068 2.14594" quat="0.707107 0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_2" size="0.006 0.0148257" pos="-0.28775 -0.248818 2.14447" quat="0.741313 0.173709 0.64829 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_3" size="0.006 0.0149713" pos="-0.31625 -0.248818 2.14045" quat="0.764944 -0.166705 0.62215 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_4" size="0.006 0.015045" pos="-0.340932 -0.263068 2.13495" quat="0.773357 -0.448285 0.448285 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_5" size="0.006 0.0149736" pos="-0.355182 -0.28775 2.12944" quat="0.765223 -0.621829 0.166619 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_6" size="0.006 0.014827" pos="-0.355182 -0.31625 2.12539" quat="0.74161 -0.647973 -0.173624 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_7" size="0.006 0.0147527" pos="-0.340932 -0.340932 2.12391" quat="0.707107 -0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_8" size="0.006 0.014827" pos="-0.31625 -0.355182 2.12539" quat="0.670831 -0.191943 -0.71634 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_9" size="0.006 0.0149736" pos="-0.28775 -0.355182 2.12944" quat="0.643765 0.198054 -0.739149 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_10" size="0.006 0.015045" pos="-0.263068 -0.340932 2.13495" quat="0.633971 0.546846 -0.546846 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_2_11" size="0.006 0.0149713" pos="-0.248818 -0.31625 2.14045" quat="0.644097 0.738879 -0.197982 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_2_3" size="0.051 0.158879" pos="-0.302 0 2.29808" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_2_3_0" size="0.006 0.0147623" pos="-0.248818 0.01425 2.16364" quat="0.719758 0.67057 0.179679 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_1" size="0.006 0.0148245" pos="-0.263068 0.0389317 2.16165" quat="0.74105 0.474787 0.474787 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_2" size="0.006 0.0148868" pos="-0.28775 0.0531817 2.1582" quat="0.752976 0.170315 0.635626 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_3" size="0.006 0.0148873" pos="-0.31625 0.0531817 2.15421" quat="0.753057 -0.170291 0.635536 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_4" size="0.006 0.0148252" pos="-0.340932 0.0389317 2.15075" quat="0.741216 -0.474657 0.474657 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_5" size="0.006 0.0147624" pos="-0.355182 0.01425 2.14875" quat="0.719845 -0.670483 0.179655 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_6" size="0.006 0.0147624" pos="-0.355182 -0.01425 2.14875" quat="0.694135 -0.695316 -0.186309 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_7" size="0.006 0.0148252" pos="-0.340932 -0.0389317 2.15075" quat="0.671266 -0.524119 -0.524119 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_8" size="0.006 0.0148873" pos="-0.31625 -0.0531817 2.15421" quat="0.657956 -0.194905 -0.727397 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_9" size="0.006 0.0148868" pos="-0.28775 -0.0531817 2.1582" quat="0.658048 0.194884 -0.727319 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_10" size="0.006 0.0148245" pos="-0.263068 -0.0389317 2.16165" quat="0.67145 0.524001 -0.524001 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_3_11" size="0.006 0.0147623" pos="-0.248818 -0.01425 2.16364" quat="0.694225 0.695233 -0.186287 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_2_4" size="0.051 0.160418" pos="-0.302 0.302 2.2753" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_2_4_0" size="0.006 0.0149713" pos="-0.248818 0.31625 2.14045" quat="0.764944 0.62215 0.166705 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_1" size="0.006 0.015045" pos="-0.263068 0.340932 2.13495" quat="0.773357 0.448285 0.448285 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_2" size="0.006 0.0149736" pos="-0.28775 0.355182 2.12944" quat="0.765223 0.166619 0.621829 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_3" size="0.006 0.014827" pos="-0.31625 0.355182 2.12539" quat="0.74161 -0.173624 0.647973 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_4" size="0.006 0.0147527" pos="-0.340932 0.340932 2.12391" quat="0.707107 -0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_5" size="0.006 0.014827" pos="-0.355182 0.31625 2.12539" quat="0.670831 -0.71634 0.191943 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_6" size="0.006 0.0149736" pos="-0.355182 0.28775 2.12944" quat="0.643765 -0.739149 -0.198054 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_7" size="0.006 0.015045" pos="-0.340932 0.263068 2.13495" quat="0.633971 -0.546846 -0.546846 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_8" size="0.006 0.0149713" pos="-0.31625 0.248818 2.14045" quat="0.644097 -0.197982 -0.738879 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_9" size="0.006 0.0148257" pos="-0.28775 0.248818 2.14447" quat="0.671159 0.191866 -0.716053 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_10" size="0.006 0.0147527" pos="-0.263068 0.263068 2.14594" quat="0.707107 0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_4_11" size="0.006 0.0148257" pos="-0.248818 0.28775 2.14447" quat="0.741313 0.64829 -0.173709 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_2_5" size="0.051 0.163666" pos="-0.302 0.604 2.207" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_2_5_0" size="0.006 0.0154854" pos="-0.248818 0.61825 2.07348" quat="0.807456 0.569826 0.152684 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_1" size="0.006 0.0154469" pos="-0.263068 0.642932 2.06419" quat="0.805112 0.419401 0.419401 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_2" size="0.006 0.0150988" pos="-0.28775 0.657182 2.0564" quat="0.778743 0.162368 0.605967 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_3" size="0.006 0.0147848" pos="-0.31625 0.657182 2.05221" quat="0.730009 -0.176887 0.66015 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_4" size="0.006 0.0148323" pos="-0.340932 0.642932 2.05277" quat="0.669526 -0.525231 0.525231 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_5" size="0.006 0.0151908" pos="-0.355182 0.61825 2.05793" quat="0.617075 -0.760091 0.203666 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_6" size="0.006 0.0154904" pos="-0.355182 0.58975 2.06627" quat="0.58952 -0.78023 -0.209062 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_7" size="0.006 0.0154395" pos="-0.340932 0.565068 2.07555" quat="0.593747 -0.568975 -0.568975 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_8" size="0.006 0.01509" pos="-0.31625 0.550818 2.08328" quat="0.628388 -0.201335 -0.751393 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_9" size="0.006 0.0147837" pos="-0.28775 0.550818 2.08741" quat="0.683842 0.188842 -0.704769 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_10" size="0.006 0.0148297" pos="-0.263068 0.565068 2.08685" quat="0.742226 0.473868 -0.473868 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_5_11" size="0.006 0.015181" pos="-0.248818 0.58975 2.08176" quat="0.786085 0.597057 -0.159981 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_2_6" size="0.051 0.167858" pos="-0.302 0.906 2.0896" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_2_6_0" size="0.006 0.0164079" pos="-0.248818 0.92025 1.95822" quat="0.847851 0.512167 0.137235 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_1" size="0.006 0.0161133" pos="-0.263068 0.944932 1.94456" quat="0.83731 0.386595 0.386595 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_2" size="0.006 0.0152889" pos="-0.28775 0.959182 1.93407" quat="0.794521 0.157165 0.586546 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_3" size="0.006 0.0147592" pos="-0.31625 0.959182 1.92962" quat="0.71751 -0.18028 0.672814 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_4" size="0.006 0.0151087" pos="-0.340932 0.944932 1.93244" quat="0.626177 -0.551318 0.551318 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_5" size="0.006 0.0159469" pos="-0.355182 0.92025 1.94176" quat="0.556912 -0.80227 0.214968 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_6" size="0.006 0.0164131" pos="-0.355182 0.89175 1.955" quat="0.529959 -0.819128 -0.219485 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_7" size="0.006 0.0160816" pos="-0.340932 0.867068 1.9686" quat="0.548612 -0.591196 -0.591196 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_8" size="0.006 0.0152653" pos="-0.31625 0.852818 1.97892" quat="0.609519 -0.205184 -0.765758 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_9" size="0.006 0.0147588" pos="-0.28775 0.852818 1.98327" quat="0.696836 0.185633 -0.692791 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_10" size="0.006 0.0150918" pos="-0.263068 0.867068 1.98052" quat="0.778075 0.444184 -0.444184 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_2_6_11" size="0.006 0.0159126" pos="-0.248818 0.89175 1.97137" quat="0.829096 0.540055 -0.144707 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_3_0" size="0.051 0.167066" pos="0 -0.906 2.11355" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_3_0_0" size="0.006 0.0161211" pos="0.0531817 -0.89175 1.9863" quat="0.546267 0.80907 0.21679 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_1" size="0.006 0.0154928" pos="0.0389317 -0.867068 1.99753" quat="0.589324 0.571269 0.571269 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_2" size="0.006 0.0148533" pos="0.01425 -0.852818 2.00399" quat="0.664748 0.193355 0.721612 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_3" size="0.006 0.0148533" pos="-0.01425 -0.852818 2.00399" quat="0.747067 -0.17205 0.642098 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_4" size="0.006 0.0154928" pos="-0.0389317 -0.867068 1.99753" quat="0.807897 -0.416715 0.416715 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_5" size="0.006 0.0161211" pos="-0.0531817 -0.89175 1.9863" quat="0.837611 -0.527653 0.141384 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_6" size="0.006 0.0161384" pos="-0.0531817 -0.92025 1.97325" quat="0.838276 -0.526667 -0.14112 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_7" size="0.006 0.0155193" pos="-0.0389317 -0.944932 1.96189" quat="0.809448 -0.415208 -0.415208 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_8" size="0.006 0.0148584" pos="-0.01425 -0.959182 1.95531" quat="0.748021 -0.171772 -0.641061 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_9" size="0.006 0.0148584" pos="0.01425 -0.959182 1.95531" quat="0.663675 0.193602 -0.722533 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_10" size="0.006 0.0155193" pos="0.0389317 -0.944932 1.96189" quat="0.587192 0.572366 -0.572366 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_0_11" size="0.006 0.0161384" pos="0.0531817 -0.92025 1.97325" quat="0.545246 0.809713 -0.216962 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_3_1" size="0.051 0.162699" pos="0 -0.604 2.22988" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_3_1_0" size="0.006 0.0153136" pos="0.0531817 -0.58975 2.0959" quat="0.604911 0.76916 0.206096 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_1" size="0.006 0.0150538" pos="0.0389317 -0.565068 2.10301" quat="0.632841 0.5475 0.5475 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_2" size="0.006 0.0147932" pos="0.01425 -0.550818 2.1071" quat="0.680446 0.189662 0.707829 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_3" size="0.006 0.0147932" pos="-0.01425 -0.550818 2.1071" quat="0.732798 -0.176112 0.65726 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_4" size="0.006 0.0150538" pos="-0.0389317 -0.565068 2.10301" quat="0.774282 -0.447486 0.447486 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_5" size="0.006 0.0153136" pos="-0.0531817 -0.58975 2.0959" quat="0.796293 -0.584299 0.156562 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_6" size="0.006 0.0153179" pos="-0.0531817 -0.61825 2.08768" quat="0.796601 -0.583907 -0.156457 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_7" size="0.006 0.0150603" pos="-0.0389317 -0.642932 2.08052" quat="0.774948 -0.446909 -0.446909 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_8" size="0.006 0.0147944" pos="-0.01425 -0.657182 2.07638" quat="0.73317 -0.176009 -0.656874 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_9" size="0.006 0.0147944" pos="0.01425 -0.657182 2.07638" quat="0.680046 0.189758 -0.708187 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_10" size="0.006 0.0150603" pos="0.0389317 -0.642932 2.08052" quat="0.632025 0.547971 -0.547971 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_1_11" size="0.006 0.0153179" pos="0.0531817 -0.61825 2.08768" quat="0.604505 0.769458 -0.206176 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_3_2" size="0.051 0.158879" pos="0 -0.302 2.29808" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_3_2_0" size="0.006 0.0148868" pos="0.0531817 -0.28775 2.1582" quat="0.658048 0.727319 0.194884 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_1" size="0.006 0.0148245" pos="0.0389317 -0.263068 2.16165" quat="0.67145 0.524001 0.524001 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_2" size="0.006 0.0147623" pos="0.01425 -0.248818 2.16364" quat="0.694225 0.186287 0.695233 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_3" size="0.006 0.0147623" pos="-0.01425 -0.248818 2.16364" quat="0.719758 -0.179679 0.67057 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_4" size="0.006 0.0148245" pos="-0.0389317 -0.263068 2.16165" quat="0.74105 -0.474787 0.474787 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_5" size="0.006 0.0148868" pos="-0.0531817 -0.28775 2.1582" quat="0.752976 -0.635626 0.170315 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_6" size="0.006 0.0148873" pos="-0.0531817 -0.31625 2.15421" quat="0.753057 -0.635536 -0.170291 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_7" size="0.006 0.0148252" pos="-0.0389317 -0.340932 2.15075" quat="0.741216 -0.474657 -0.474657 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_8" size="0.006 0.0147624" pos="-0.01425 -0.355182 2.14875" quat="0.719845 -0.179655 -0.670483 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_9" size="0.006 0.0147624" pos="0.01425 -0.355182 2.14875" quat="0.694135 0.186309 -0.695316 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_10" size="0.006 0.0148252" pos="0.0389317 -0.340932 2.15075" quat="0.671266 0.524119 -0.524119 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_2_11" size="0.006 0.0148873" pos="0.0531817 -0.31625 2.15421" quat="0.657956 0.727397 -0.194905 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_3_3" size="0.051 0.155299" pos="0 0 2.3227" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_3_3_0" size="0.006 0.0147527" pos="0.0531817 0.01425 2.17725" quat="0.707107 0.683013 0.183013 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_1" size="0.006 0.0147527" pos="0.0389317 0.0389317 2.17725" quat="0.707107 0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_2" size="0.006 0.0147527" pos="0.01425 0.0531817 2.17725" quat="0.707107 0.183013 0.683013 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_3" size="0.006 0.0147527" pos="-0.01425 0.0531817 2.17725" quat="0.707107 -0.183013 0.683013 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_4" size="0.006 0.0147527" pos="-0.0389317 0.0389317 2.17725" quat="0.707107 -0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_5" size="0.006 0.0147527" pos="-0.0531817 0.01425 2.17725" quat="0.707107 -0.683013 0.183013 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_6" size="0.006 0.0147527" pos="-0.0531817 -0.01425 2.17725" quat="0.707107 -0.683013 -0.183013 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_7" size="0.006 0.0147527" pos="-0.0389317 -0.0389317 2.17725" quat="0.707107 -0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_8" size="0.006 0.0147527" pos="-0.01425 -0.0531817 2.17725" quat="0.707107 -0.183013 -0.683013 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_9" size="0.006 0.0147527" pos="0.01425 -0.0531817 2.17725" quat="0.707107 0.183013 -0.683013 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_10" size="0.006 0.0147527" pos="0.0389317 -0.0389317 2.17725" quat="0.707107 0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_3_11" size="0.006 0.0147527" pos="0.0531817 -0.01425 2.17725" quat="0.707107 0.683013 -0.183013 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_3_4" size="0.051 0.158879" pos="0 0.302 2.29808" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_3_4_0" size="0.006 0.0148873" pos="0.0531817 0.31625 2.15421" quat="0.753057 0.635536 0.170291 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_1" size="0.006 0.0148252" pos="0.0389317 0.340932 2.15075" quat="0.741216 0.474657 0.474657 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_2" size="0.006 0.0147624" pos="0.01425 0.355182 2.14875" quat="0.719845 0.179655 0.670483 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_3" size="0.006 0.0147624" pos="-0.01425 0.355182 2.14875" quat="0.694135 -0.186309 0.695316 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_4" size="0.006 0.0148252" pos="-0.0389317 0.340932 2.15075" quat="0.671266 -0.524119 0.524119 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_5" size="0.006 0.0148873" pos="-0.0531817 0.31625 2.15421" quat="0.657956 -0.727397 0.194905 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_6" size="0.006 0.0148868" pos="-0.0531817 0.28775 2.1582" quat="0.658048 -0.727319 -0.194884 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_7" size="0.006 0.0148245" pos="-0.0389317 0.263068 2.16165" quat="0.67145 -0.524001 -0.524001 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_8" size="0.006 0.0147623" pos="-0.01425 0.248818 2.16364" quat="0.694225 -0.186287 -0.695233 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_9" size="0.006 0.0147623" pos="0.01425 0.248818 2.16364" quat="0.719758 0.179679 -0.67057 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_10" size="0.006 0.0148245" pos="0.0389317 0.263068 2.16165" quat="0.74105 0.474787 -0.474787 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_4_11" size="0.006 0.0148868" pos="0.0531817 0.28775 2.1582" quat="0.752976 0.635626 -0.170315 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_3_5" size="0.051 0.162699" pos="0 0.604 2.22988" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_3_5_0" size="0.006 0.0153179" pos="0.0531817 0.61825 2.08768" quat="0.796601 0.583907 0.156457 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_1" size="0.006 0.0150603" pos="0.0389317 0.642932 2.08052" quat="0.774948 0.446909 0.446909 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_2" size="0.006 0.0147944" pos="0.01425 0.657182 2.07638" quat="0.73317 0.176009 0.656874 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_3" size="0.006 0.0147944" pos="-0.01425 0.657182 2.07638" quat="0.680046 -0.189758 0.708187 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_4" size="0.006 0.0150603" pos="-0.0389317 0.642932 2.08052" quat="0.632025 -0.547971 0.547971 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_5" size="0.006 0.0153179" pos="-0.0531817 0.61825 2.08768" quat="0.604505 -0.769458 0.206176 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_6" size="0.006 0.0153136" pos="-0.0531817 0.58975 2.0959" quat="0.604911 -0.76916 -0.206096 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_7" size="0.006 0.0150538" pos="-0.0389317 0.565068 2.10301" quat="0.632841 -0.5475 -0.5475 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_8" size="0.006 0.0147932" pos="-0.01425 0.550818 2.1071" quat="0.680446 -0.189662 -0.707829 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_9" size="0.006 0.0147932" pos="0.01425 0.550818 2.1071" quat="0.732798 0.176112 -0.65726 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_10" size="0.006 0.0150538" pos="0.0389317 0.565068 2.10301" quat="0.774282 0.447486 -0.447486 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_5_11" size="0.006 0.0153136" pos="0.0531817 0.58975 2.0959" quat="0.796293 0.584299 -0.156562 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_3_6" size="0.051 0.167066" pos="0 0.906 2.11355" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_3_6_0" size="0.006 0.0161384" pos="0.0531817 0.92025 1.97325" quat="0.838276 0.526667 0.14112 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_1" size="0.006 0.0155193" pos="0.0389317 0.944932 1.96189" quat="0.809448 0.415208 0.415208 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_2" size="0.006 0.0148584" pos="0.01425 0.959182 1.95531" quat="0.748021 0.171772 0.641061 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_3" size="0.006 0.0148584" pos="-0.01425 0.959182 1.95531" quat="0.663675 -0.193602 0.722533 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_4" size="0.006 0.0155193" pos="-0.0389317 0.944932 1.96189" quat="0.587192 -0.572366 0.572366 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_5" size="0.006 0.0161384" pos="-0.0531817 0.92025 1.97325" quat="0.545246 -0.809713 0.216962 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_6" size="0.006 0.0161211" pos="-0.0531817 0.89175 1.9863" quat="0.546267 -0.80907 -0.21679 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_7" size="0.006 0.0154928" pos="-0.0389317 0.867068 1.99753" quat="0.589324 -0.571269 -0.571269 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_8" size="0.006 0.0148533" pos="-0.01425 0.852818 2.00399" quat="0.664748 -0.193355 -0.721612 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_9" size="0.006 0.0148533" pos="0.01425 0.852818 2.00399" quat="0.747067 0.17205 -0.642098 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_10" size="0.006 0.0154928" pos="0.0389317 0.867068 1.99753" quat="0.807897 0.416715 -0.416715 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_3_6_11" size="0.006 0.0161211" pos="0.0531817 0.89175 1.9863" quat="0.837611 0.527653 -0.141384 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_4_0" size="0.051 0.167858" pos="0.302 -0.906 2.0896" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_4_0_0" size="0.006 0.0164131" pos="0.355182 -0.89175 1.955" quat="0.529959 0.819128 0.219485 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_1" size="0.006 0.0160816" pos="0.340932 -0.867068 1.9686" quat="0.548612 0.591196 0.591196 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_2" size="0.006 0.0152653" pos="0.31625 -0.852818 1.97892" quat="0.609519 0.205184 0.765758 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_3" size="0.006 0.0147588" pos="0.28775 -0.852818 1.98327" quat="0.696836 -0.185633 0.692791 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_4" size="0.006 0.0150918" pos="0.263068 -0.867068 1.98052" quat="0.778075 -0.444184 0.444184 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_5" size="0.006 0.0159126" pos="0.248818 -0.89175 1.97137" quat="0.829096 -0.540055 0.144707 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_6" size="0.006 0.0164079" pos="0.248818 -0.92025 1.95822" quat="0.847851 -0.512167 -0.137235 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_7" size="0.006 0.0161133" pos="0.263068 -0.944932 1.94456" quat="0.83731 -0.386595 -0.386595 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_8" size="0.006 0.0152889" pos="0.28775 -0.959182 1.93407" quat="0.794521 -0.157165 -0.586546 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_9" size="0.006 0.0147592" pos="0.31625 -0.959182 1.92962" quat="0.71751 0.18028 -0.672814 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_10" size="0.006 0.0151087" pos="0.340932 -0.944932 1.93244" quat="0.626177 0.551318 -0.551318 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_0_11" size="0.006 0.0159469" pos="0.355182 -0.92025 1.94176" quat="0.556912 0.80227 -0.214968 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_4_1" size="0.051 0.163666" pos="0.302 -0.604 2.207" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_4_1_0" size="0.006 0.0154904" pos="0.355182 -0.58975 2.06627" quat="0.58952 0.78023 0.209062 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_1" size="0.006 0.0154395" pos="0.340932 -0.565068 2.07555" quat="0.593747 0.568975 0.568975 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_2" size="0.006 0.01509" pos="0.31625 -0.550818 2.08328" quat="0.628388 0.201335 0.751393 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_3" size="0.006 0.0147837" pos="0.28775 -0.550818 2.08741" quat="0.683842 -0.188842 0.704769 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_4" size="0.006 0.0148297" pos="0.263068 -0.565068 2.08685" quat="0.742226 -0.473868 0.473868 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_5" size="0.006 0.015181" pos="0.248818 -0.58975 2.08176" quat="0.786085 -0.597057 0.159981 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_6" size="0.006 0.0154854" pos="0.248818 -0.61825 2.07348" quat="0.807456 -0.569826 -0.152684 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_7" size="0.006 0.0154469" pos="0.263068 -0.642932 2.06419" quat="0.805112 -0.419401 -0.419401 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_8" size="0.006 0.0150988" pos="0.28775 -0.657182 2.0564" quat="0.778743 -0.162368 -0.605967 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_9" size="0.006 0.0147848" pos="0.31625 -0.657182 2.05221" quat="0.730009 0.176887 -0.66015 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_10" size="0.006 0.0148323" pos="0.340932 -0.642932 2.05277" quat="0.669526 0.525231 -0.525231 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_1_11" size="0.006 0.0151908" pos="0.355182 -0.61825 2.05793" quat="0.617075 0.760091 -0.203666 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_4_2" size="0.051 0.160418" pos="0.302 -0.302 2.2753" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_4_2_0" size="0.006 0.0149736" pos="0.355182 -0.28775 2.12944" quat="0.643765 0.739149 0.198054 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_1" size="0.006 0.015045" pos="0.340932 -0.263068 2.13495" quat="0.633971 0.546846 0.546846 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_2" size="0.006 0.0149713" pos="0.31625 -0.248818 2.14045" quat="0.644097 0.197982 0.738879 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_3" size="0.006 0.0148257" pos="0.28775 -0.248818 2.14447" quat="0.671159 -0.191866 0.716053 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_4" size="0.006 0.0147527" pos="0.263068 -0.263068 2.14594" quat="0.707107 -0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_5" size="0.006 0.0148257" pos="0.248818 -0.28775 2.14447" quat="0.741313 -0.64829 0.173709 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_6" size="0.006 0.0149713" pos="0.248818 -0.31625 2.14045" quat="0.764944 -0.62215 -0.166705 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_7" size="0.006 0.015045" pos="0.263068 -0.340932 2.13495" quat="0.773357 -0.448285 -0.448285 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_8" size="0.006 0.0149736" pos="0.28775 -0.355182 2.12944" quat="0.765223 -0.166619 -0.621829 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_9" size="0.006 0.014827" pos="0.31625 -0.355182 2.12539" quat="0.74161 0.173624 -0.647973 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_10" size="0.006 0.0147527" pos="0.340932 -0.340932 2.12391" quat="0.707107 0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_2_11" size="0.006 0.014827" pos="0.355182 -0.31625 2.12539" quat="0.670831 0.71634 -0.191943 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_4_3" size="0.051 0.158879" pos="0.302 0 2.29808" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_4_3_0" size="0.006 0.0147624" pos="0.355182 0.01425 2.14875" quat="0.694135 0.695316 0.186309 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_1" size="0.006 0.0148252" pos="0.340932 0.0389317 2.15075" quat="0.671266 0.524119 0.524119 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_2" size="0.006 0.0148873" pos="0.31625 0.0531817 2.15421" quat="0.657956 0.194905 0.727397 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_3" size="0.006 0.0148868" pos="0.28775 0.0531817 2.1582" quat="0.658048 -0.194884 0.727319 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_4" size="0.006 0.0148245" pos="0.263068 0.0389317 2.16165" quat="0.67145 -0.524001 0.524001 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_5" size="0.006 0.0147623" pos="0.248818 0.01425 2.16364" quat="0.694225 -0.695233 0.186287 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_6" size="0.006 0.0147623" pos="0.248818 -0.01425 2.16364" quat="0.719758 -0.67057 -0.179679 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_7" size="0.006 0.0148245" pos="0.263068 -0.0389317 2.16165" quat="0.74105 -0.474787 -0.474787 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_8" size="0.006 0.0148868" pos="0.28775 -0.0531817 2.1582" quat="0.752976 -0.170315 -0.635626 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_9" size="0.006 0.0148873" pos="0.31625 -0.0531817 2.15421" quat="0.753057 0.170291 -0.635536 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_10" size="0.006 0.0148252" pos="0.340932 -0.0389317 2.15075" quat="0.741216 0.474657 -0.474657 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_3_11" size="0.006 0.0147624" pos="0.355182 -0.01425 2.14875" quat="0.719845 0.670483 -0.179655 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_4_4" size="0.051 0.160418" pos="0.302 0.302 2.2753" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_4_4_0" size="0.006 0.014827" pos="0.355182 0.31625 2.12539" quat="0.74161 0.647973 0.173624 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_1" size="0.006 0.0147527" pos="0.340932 0.340932 2.12391" quat="0.707107 0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_2" size="0.006 0.014827" pos="0.31625 0.355182 2.12539" quat="0.670831 0.191943 0.71634 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_3" size="0.006 0.0149736" pos="0.28775 0.355182 2.12944" quat="0.643765 -0.198054 0.739149 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_4" size="0.006 0.015045" pos="0.263068 0.340932 2.13495" quat="0.633971 -0.546846 0.546846 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_5" size="0.006 0.0149713" pos="0.248818 0.31625 2.14045" quat="0.644097 -0.738879 0.197982 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_6" size="0.006 0.0148257" pos="0.248818 0.28775 2.14447" quat="0.671159 -0.716053 -0.191866 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_7" size="0.006 0.0147527" pos="0.263068 0.263068 2.14594" quat="0.707107 -0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_8" size="0.006 0.0148257" pos="0.28775 0.248818 2.14447" quat="0.741313 -0.173709 -0.64829 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_9" size="0.006 0.0149713" pos="0.31625 0.248818 2.14045" quat="0.764944 0.166705 -0.62215 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_10" size="0.006 0.015045" pos="0.340932 0.263068 2.13495" quat="0.773357 0.448285 -0.448285 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_4_11" size="0.006 0.0149736" pos="0.355182 0.28775 2.12944" quat="0.765223 0.621829 -0.166619 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_4_5" size="0.051 0.163666" pos="0.302 0.604 2.207" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_4_5_0" size="0.006 0.0151908" pos="0.355182 0.61825 2.05793" quat="0.786904 0.596049 0.159711 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_1" size="0.006 0.0148323" pos="0.340932 0.642932 2.05277" quat="0.742789 0.473426 0.473426 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_2" size="0.006 0.0147848" pos="0.31625 0.657182 2.05221" quat="0.683438 0.18894 0.705135 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_3" size="0.006 0.0150988" pos="0.28775 0.657182 2.0564" quat="0.627343 -0.201553 0.752208 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_4" size="0.006 0.0154469" pos="0.263068 0.642932 2.06419" quat="0.593123 -0.5693 0.5693 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_5" size="0.006 0.0154854" pos="0.248818 0.61825 2.07348" quat="0.589927 -0.779943 0.208985 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_6" size="0.006 0.015181" pos="0.248818 0.58975 2.08176" quat="0.618119 -0.7593 -0.203454 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_7" size="0.006 0.0148297" pos="0.263068 0.565068 2.08685" quat="0.67015 -0.524833 -0.524833 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_8" size="0.006 0.0147837" pos="0.28775 0.550818 2.08741" quat="0.72963 -0.176991 -0.66054 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_9" size="0.006 0.01509" pos="0.31625 0.550818 2.08328" quat="0.7779 0.162639 -0.606977 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_10" size="0.006 0.0154395" pos="0.340932 0.565068 2.07555" quat="0.804652 0.419842 -0.419842 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_5_11" size="0.006 0.0154904" pos="0.355182 0.58975 2.06627" quat="0.807754 0.569433 -0.152579 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_4_6" size="0.051 0.167858" pos="0.302 0.906 2.0896" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_4_6_0" size="0.006 0.0159469" pos="0.355182 0.92025 1.94176" quat="0.830572 0.537936 0.144139 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_1" size="0.006 0.0151087" pos="0.340932 0.944932 1.93244" quat="0.779681 0.442774 0.442774 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_2" size="0.006 0.0147592" pos="0.31625 0.959182 1.92962" quat="0.696549 0.185705 0.693061 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_3" size="0.006 0.0152889" pos="0.28775 0.959182 1.93407" quat="0.607237 -0.205637 0.767448 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_4" size="0.006 0.0161133" pos="0.263068 0.944932 1.94456" quat="0.546728 -0.592068 0.592068 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_5" size="0.006 0.0164079" pos="0.248818 0.92025 1.95822" quat="0.530234 -0.818962 0.21944 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_6" size="0.006 0.0159126" pos="0.248818 0.89175 1.97137" quat="0.559106 -0.800845 -0.214586 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_7" size="0.006 0.0150918" pos="0.263068 0.867068 1.98052" quat="0.628171 -0.550182 -0.550182 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_8" size="0.006 0.0147588" pos="0.28775 0.852818 1.98327" quat="0.71723 -0.180354 -0.673092 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_9" size="0.006 0.0152653" pos="0.31625 0.852818 1.97892" quat="0.792771 0.157755 -0.58875 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_10" size="0.006 0.0160816" pos="0.340932 0.867068 1.9686" quat="0.836077 0.387928 -0.387928 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_4_6_11" size="0.006 0.0164131" pos="0.355182 0.89175 1.955" quat="0.848023 0.511901 -0.137164 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_5_1" size="0.051 0.16626" pos="0.604 -0.604 2.13725" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_5_1_0" size="0.006 0.0157381" pos="0.657182 -0.58975 1.99092" quat="0.570835 0.793088 0.212507 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_1" size="0.006 0.0160385" pos="0.642932 -0.565068 2.00269" quat="0.551215 0.589984 0.589984 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_2" size="0.006 0.015716" pos="0.61825 -0.550818 2.0144" quat="0.572398 0.212225 0.792036 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_3" size="0.006 0.0150779" pos="0.58975 -0.550818 2.02293" quat="0.629852 -0.201029 0.750249 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_4" size="0.006 0.0147527" pos="0.565068 -0.565068 2.02605" quat="0.707107 -0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_5" size="0.006 0.0150779" pos="0.550818 -0.58975 2.02293" quat="0.776715 -0.608391 0.163018 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_6" size="0.006 0.015716" pos="0.550818 -0.61825 2.0144" quat="0.819976 -0.552894 -0.148148 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_7" size="0.006 0.0160385" pos="0.565068 -0.642932 2.00269" quat="0.834363 -0.389768 -0.389768 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_8" size="0.006 0.0157381" pos="0.58975 -0.657182 1.99092" quat="0.821065 -0.147743 -0.551384 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_9" size="0.006 0.0150912" pos="0.61825 -0.657182 1.98226" quat="0.778018 0.162601 -0.606835 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_10" size="0.006 0.0147527" pos="0.642932 -0.642932 1.97908" quat="0.707107 0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_1_11" size="0.006 0.0150912" pos="0.657182 -0.61825 1.98226" quat="0.628242 0.751508 -0.201366 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_5_2" size="0.051 0.163666" pos="0.604 -0.302 2.207" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_5_2_0" size="0.006 0.0150988" pos="0.657182 -0.28775 2.0564" quat="0.627343 0.752208 0.201553 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_1" size="0.006 0.0154469" pos="0.642932 -0.263068 2.06419" quat="0.593123 0.5693 0.5693 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_2" size="0.006 0.0154854" pos="0.61825 -0.248818 2.07348" quat="0.589927 0.208985 0.779943 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_3" size="0.006 0.015181" pos="0.58975 -0.248818 2.08176" quat="0.618119 -0.203454 0.7593 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_4" size="0.006 0.0148297" pos="0.565068 -0.263068 2.08685" quat="0.67015 -0.524833 0.524833 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_5" size="0.006 0.0147837" pos="0.550818 -0.28775 2.08741" quat="0.72963 -0.66054 0.176991 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_6" size="0.006 0.01509" pos="0.550818 -0.31625 2.08328" quat="0.7779 -0.606977 -0.162639 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_7" size="0.006 0.0154395" pos="0.565068 -0.340932 2.07555" quat="0.804652 -0.419842 -0.419842 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_8" size="0.006 0.0154904" pos="0.58975 -0.355182 2.06627" quat="0.807754 -0.152579 -0.569433 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_9" size="0.006 0.0151908" pos="0.61825 -0.355182 2.05793" quat="0.786904 0.159711 -0.596049 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_10" size="0.006 0.0148323" pos="0.642932 -0.340932 2.05277" quat="0.742789 0.473426 -0.473426 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_2_11" size="0.006 0.0147848" pos="0.657182 -0.31625 2.05221" quat="0.683438 0.705135 -0.18894 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_5_3" size="0.051 0.162699" pos="0.604 0 2.22988" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_5_3_0" size="0.006 0.0147944" pos="0.657182 0.01425 2.07638" quat="0.680046 0.708187 0.189758 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_1" size="0.006 0.0150603" pos="0.642932 0.0389317 2.08052" quat="0.632025 0.547971 0.547971 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_2" size="0.006 0.0153179" pos="0.61825 0.0531817 2.08768" quat="0.604505 0.206176 0.769458 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_3" size="0.006 0.0153136" pos="0.58975 0.0531817 2.0959" quat="0.604911 -0.206096 0.76916 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_4" size="0.006 0.0150538" pos="0.565068 0.0389317 2.10301" quat="0.632841 -0.5475 0.5475 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_5" size="0.006 0.0147932" pos="0.550818 0.01425 2.1071" quat="0.680446 -0.707829 0.189662 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_6" size="0.006 0.0147932" pos="0.550818 -0.01425 2.1071" quat="0.732798 -0.65726 -0.176112 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_7" size="0.006 0.0150538" pos="0.565068 -0.0389317 2.10301" quat="0.774282 -0.447486 -0.447486 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_8" size="0.006 0.0153136" pos="0.58975 -0.0531817 2.0959" quat="0.796293 -0.156562 -0.584299 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_9" size="0.006 0.0153179" pos="0.61825 -0.0531817 2.08768" quat="0.796601 0.156457 -0.583907 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_10" size="0.006 0.0150603" pos="0.642932 -0.0389317 2.08052" quat="0.774948 0.446909 -0.446909 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_3_11" size="0.006 0.0147944" pos="0.657182 -0.01425 2.07638" quat="0.73317 0.656874 -0.176009 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_5_4" size="0.051 0.163666" pos="0.604 0.302 2.207" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_5_4_0" size="0.006 0.0147848" pos="0.657182 0.31625 2.05221" quat="0.730009 0.66015 0.176887 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_1" size="0.006 0.0148323" pos="0.642932 0.340932 2.05277" quat="0.669526 0.525231 0.525231 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_2" size="0.006 0.0151908" pos="0.61825 0.355182 2.05793" quat="0.617075 0.203666 0.760091 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_3" size="0.006 0.0154904" pos="0.58975 0.355182 2.06627" quat="0.58952 -0.209062 0.78023 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_4" size="0.006 0.0154395" pos="0.565068 0.340932 2.07555" quat="0.593747 -0.568975 0.568975 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_5" size="0.006 0.01509" pos="0.550818 0.31625 2.08328" quat="0.628388 -0.751393 0.201335 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_6" size="0.006 0.0147837" pos="0.550818 0.28775 2.08741" quat="0.683842 -0.704769 -0.188842 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_7" size="0.006 0.0148297" pos="0.565068 0.263068 2.08685" quat="0.742226 -0.473868 -0.473868 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_8" size="0.006 0.015181" pos="0.58975 0.248818 2.08176" quat="0.786085 -0.159981 -0.597057 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_9" size="0.006 0.0154854" pos="0.61825 0.248818 2.07348" quat="0.807456 0.152684 -0.569826 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_10" size="0.006 0.0154469" pos="0.642932 0.263068 2.06419" quat="0.805112 0.419401 -0.419401 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_4_11" size="0.006 0.0150988" pos="0.657182 0.28775 2.0564" quat="0.778743 0.605967 -0.162368 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_5_5" size="0.051 0.16626" pos="0.604 0.604 2.13725" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_5_5_0" size="0.006 0.0150912" pos="0.657182 0.61825 1.98226" quat="0.778018 0.606835 0.162601 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_1" size="0.006 0.0147527" pos="0.642932 0.642932 1.97908" quat="0.707107 0.5 0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_2" size="0.006 0.0150912" pos="0.61825 0.657182 1.98226" quat="0.628242 0.201366 0.751508 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_3" size="0.006 0.0157381" pos="0.58975 0.657182 1.99092" quat="0.570835 -0.212507 0.793088 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_4" size="0.006 0.0160385" pos="0.565068 0.642932 2.00269" quat="0.551215 -0.589984 0.589984 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_5" size="0.006 0.015716" pos="0.550818 0.61825 2.0144" quat="0.572398 -0.792036 0.212225 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_6" size="0.006 0.0150779" pos="0.550818 0.58975 2.02293" quat="0.629852 -0.750249 -0.201029 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_7" size="0.006 0.0147527" pos="0.565068 0.565068 2.02605" quat="0.707107 -0.5 -0.5 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_8" size="0.006 0.0150779" pos="0.58975 0.550818 2.02293" quat="0.776715 -0.163018 -0.608391 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_9" size="0.006 0.015716" pos="0.61825 0.550818 2.0144" quat="0.819976 0.148148 -0.552894 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_10" size="0.006 0.0160385" pos="0.642932 0.565068 2.00269" quat="0.834363 0.389768 -0.389768 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_5_5_11" size="0.006 0.0157381" pos="0.657182 0.58975 1.99092" quat="0.821065 0.551384 -0.147743 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_6_2" size="0.051 0.167858" pos="0.906 -0.302 2.0896" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_6_2_0" size="0.006 0.0152889" pos="0.959182 -0.28775 1.93407" quat="0.607237 0.767448 0.205637 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_1" size="0.006 0.0161133" pos="0.944932 -0.263068 1.94456" quat="0.546728 0.592068 0.592068 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_2" size="0.006 0.0164079" pos="0.92025 -0.248818 1.95822" quat="0.530234 0.21944 0.818962 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_3" size="0.006 0.0159126" pos="0.89175 -0.248818 1.97137" quat="0.559106 -0.214586 0.800845 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_4" size="0.006 0.0150918" pos="0.867068 -0.263068 1.98052" quat="0.628171 -0.550182 0.550182 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_5" size="0.006 0.0147588" pos="0.852818 -0.28775 1.98327" quat="0.71723 -0.673092 0.180354 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_6" size="0.006 0.0152653" pos="0.852818 -0.31625 1.97892" quat="0.792771 -0.58875 -0.157755 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_7" size="0.006 0.0160816" pos="0.867068 -0.340932 1.9686" quat="0.836077 -0.387928 -0.387928 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_8" size="0.006 0.0164131" pos="0.89175 -0.355182 1.955" quat="0.848023 -0.137164 -0.511901 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_9" size="0.006 0.0159469" pos="0.92025 -0.355182 1.94176" quat="0.830572 0.144139 -0.537936 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_10" size="0.006 0.0151087" pos="0.944932 -0.340932 1.93244" quat="0.779681 0.442774 -0.442774 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_2_11" size="0.006 0.0147592" pos="0.959182 -0.31625 1.92962" quat="0.696549 0.693061 -0.185705 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_6_3" size="0.051 0.167066" pos="0.906 0 2.11355" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_6_3_0" size="0.006 0.0148584" pos="0.959182 0.01425 1.95531" quat="0.663675 0.722533 0.193602 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_1" size="0.006 0.0155193" pos="0.944932 0.0389317 1.96189" quat="0.587192 0.572366 0.572366 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_2" size="0.006 0.0161384" pos="0.92025 0.0531817 1.97325" quat="0.545246 0.216962 0.809713 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_3" size="0.006 0.0161211" pos="0.89175 0.0531817 1.9863" quat="0.546267 -0.21679 0.80907 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_4" size="0.006 0.0154928" pos="0.867068 0.0389317 1.99753" quat="0.589324 -0.571269 0.571269 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_5" size="0.006 0.0148533" pos="0.852818 0.01425 2.00399" quat="0.664748 -0.721612 0.193355 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_6" size="0.006 0.0148533" pos="0.852818 -0.01425 2.00399" quat="0.747067 -0.642098 -0.17205 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_7" size="0.006 0.0154928" pos="0.867068 -0.0389317 1.99753" quat="0.807897 -0.416715 -0.416715 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_8" size="0.006 0.0161211" pos="0.89175 -0.0531817 1.9863" quat="0.837611 -0.141384 -0.527653 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_9" size="0.006 0.0161384" pos="0.92025 -0.0531817 1.97325" quat="0.838276 0.14112 -0.526667 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_10" size="0.006 0.0155193" pos="0.944932 -0.0389317 1.96189" quat="0.809448 0.415208 -0.415208 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_3_11" size="0.006 0.0148584" pos="0.959182 -0.01425 1.95531" quat="0.748021 0.641061 -0.171772 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="nozzle_6_4" size="0.051 0.167858" pos="0.906 0.302 2.0896" type="cylinder" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.62 0.63 0.62 1"/>
    <geom name="weld_6_4_0" size="0.006 0.0147592" pos="0.959182 0.31625 1.92962" quat="0.71751 0.672814 0.18028 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_1" size="0.006 0.0151087" pos="0.944932 0.340932 1.93244" quat="0.626177 0.551318 0.551318 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_2" size="0.006 0.0159469" pos="0.92025 0.355182 1.94176" quat="0.556912 0.214968 0.80227 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_3" size="0.006 0.0164131" pos="0.89175 0.355182 1.955" quat="0.529959 -0.219485 0.819128 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_4" size="0.006 0.0160816" pos="0.867068 0.340932 1.9686" quat="0.548612 -0.591196 0.591196 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_5" size="0.006 0.0152653" pos="0.852818 0.31625 1.97892" quat="0.609519 -0.765758 0.205184 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_6" size="0.006 0.0147588" pos="0.852818 0.28775 1.98327" quat="0.696836 -0.692791 -0.185633 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_7" size="0.006 0.0150918" pos="0.867068 0.263068 1.98052" quat="0.778075 -0.444184 -0.444184 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_8" size="0.006 0.0159126" pos="0.89175 0.248818 1.97137" quat="0.829096 -0.144707 -0.540055 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_9" size="0.006 0.0164079" pos="0.92025 0.248818 1.95822" quat="0.847851 0.137235 -0.512167 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_10" size="0.006 0.0161133" pos="0.944932 0.263068 1.94456" quat="0.83731 0.386595 -0.386595 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="weld_6_4_11" size="0.006 0.0152889" pos="0.959182 0.28775 1.93407" quat="0.794521 0.586546 -0.157165 0" type="capsule" contype="0" conaffinity="5" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.55 0.45 0.32 1"/>
    <geom name="wall_0" size="0.01 0.0832402 0.412093" pos="1.21286 0.341416 2.17149" quat="0.990603 0 0 0.136768" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_1" size="0.01 0.0832402 0.412093" pos="1.15792 0.496806 2.17149" quat="0.979537 0 0 0.201263" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_2" size="0.01 0.0832402 0.412093" pos="1.08317 0.643694 2.17149" quat="0.964277 0 0 0.264897" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_3" size="0.01 0.0832402 0.412093" pos="0.989884 0.77957 2.17149" quat="0.944887 0 0 0.327397" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_4" size="0.01 0.0832402 0.412093" pos="0.879662 0.902106 2.17149" quat="0.921451 0 0 0.388494" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_5" size="0.01 0.0832402 0.412093" pos="0.754387 1.00921 2.17149" quat="0.894069 0 0 0.447928" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_6" size="0.01 0.0832402 0.412093" pos="0.616206 1.09904 2.17149" quat="0.862859 0 0 0.505444" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_7" size="0.01 0.0832402 0.412093" pos="0.46748 1.17007 2.17149" quat="0.827954 0 0 0.560796" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_8" size="0.01 0.0832402 0.412093" pos="0.310756 1.22108 2.17149" quat="0.789504 0 0 0.613746" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_9" size="0.01 0.0832402 0.412093" pos="0.148715 1.25119 2.17149" quat="0.747672 0 0 0.664068" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_10" size="0.01 0.0832402 0.412093" pos="-0.0158707 1.2599 2.17149" quat="0.702639 0 0 0.711546" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_11" size="0.01 0.0832402 0.412093" pos="-0.180185 1.24705 2.17149" quat="0.654598 0 0 0.755977" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_12" size="0.01 0.0832402 0.412093" pos="-0.341416 1.21286 2.17149" quat="0.603753 0 0 0.797172" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_13" size="0.01 0.0832402 0.412093" pos="-0.496806 1.15792 2.17149" quat="0.550323 0 0 0.834952" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_14" size="0.01 0.0832402 0.412093" pos="-0.643694 1.08317 2.17149" quat="0.494536 0 0 0.869157" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_15" size="0.01 0.0832402 0.412093" pos="-0.77957 0.989884 2.17149" quat="0.436631 0 0 0.899641" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_16" size="0.01 0.0832402 0.412093" pos="-0.902106 0.879662 2.17149" quat="0.376857 0 0 0.926271" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_17" size="0.01 0.0832402 0.412093" pos="-1.00921 0.754387 2.17149" quat="0.315469 0 0 0.948936" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_18" size="0.01 0.0832402 0.412093" pos="-1.09904 0.616206 2.17149" quat="0.25273 0 0 0.967537" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_19" size="0.01 0.0832402 0.412093" pos="-1.17007 0.46748 2.17149" quat="0.188909 0 0 0.981995" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_20" size="0.01 0.0832402 0.412093" pos="-1.22108 0.310756 2.17149" quat="0.124279 0 0 0.992247" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_21" size="0.01 0.0832402 0.412093" pos="-1.25119 0.148715 2.17149" quat="0.0591173 0 0 0.998251" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_22" size="0.01 0.0832402 0.412093" pos="-1.2599 -0.0158707 2.17149" quat="-0.00629803 0 0 0.99998" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_23" size="0.01 0.0832402 0.412093" pos="-1.24705 -0.180185 2.17149" quat="-0.0716864 0 0 0.997427" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_24" size="0.01 0.0832402 0.412093" pos="-1.21286 -0.341416 2.17149" quat="-0.136768 0 0 0.990603" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_25" size="0.01 0.0832402 0.412093" pos="-1.15792 -0.496806 2.17149" quat="-0.201263 0 0 0.979537" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_26" size="0.01 0.0832402 0.412093" pos="-1.08317 -0.643694 2.17149" quat="-0.264897 0 0 0.964277" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_27" size="0.01 0.0832402 0.412093" pos="-0.989884 -0.77957 2.17149" quat="-0.327397 0 0 0.944887" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_28" size="0.01 0.0832402 0.412093" pos="-0.879662 -0.902106 2.17149" quat="-0.388494 0 0 0.921451" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_29" size="0.01 0.0832402 0.412093" pos="-0.754387 -1.00921 2.17149" quat="-0.447928 0 0 0.894069" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_30" size="0.01 0.0832402 0.412093" pos="-0.616206 -1.09904 2.17149" quat="-0.505444 0 0 0.862859" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_31" size="0.01 0.0832402 0.412093" pos="-0.46748 -1.17007 2.17149" quat="-0.560796 0 0 0.827954" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_32" size="0.01 0.0832402 0.412093" pos="-0.310756 -1.22108 2.17149" quat="-0.613746 0 0 0.789504" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_33" size="0.01 0.0832402 0.412093" pos="-0.148715 -1.25119 2.17149" quat="-0.664068 0 0 0.747672" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_34" size="0.01 0.0832402 0.412093" pos="0.0158707 -1.2599 2.17149" quat="-0.711546 0 0 0.702639" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_35" size="0.01 0.0832402 0.412093" pos="0.180185 -1.24705 2.17149" quat="-0.755977 0 0 0.654598" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_36" size="0.01 0.0832402 0.412093" pos="0.341416 -1.21286 2.17149" quat="-0.797172 0 0 0.603753" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_37" size="0.01 0.0832402 0.412093" pos="0.496806 -1.15792 2.17149" quat="-0.834952 0 0 0.550323" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_38" size="0.01 0.0832402 0.412093" pos="0.643694 -1.08317 2.17149" quat="-0.869157 0 0 0.494536" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_39" size="0.01 0.0832402 0.412093" pos="0.77957 -0.989884 2.17149" quat="-0.899641 0 0 0.436631" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_40" size="0.01 0.0832402 0.412093" pos="0.902106 -0.879662 2.17149" quat="-0.926271 0 0 0.376857" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_41" size="0.01 0.0832402 0.412093" pos="1.00921 -0.754387 2.17149" quat="-0.948936 0 0 0.315469" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_42" size="0.01 0.0832402 0.412093" pos="1.09904 -0.616206 2.17149" quat="-0.967537 0 0 0.25273" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_43" size="0.01 0.0832402 0.412093" pos="1.17007 -0.46748 2.17149" quat="-0.981995 0 0 0.188909" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_44" size="0.01 0.0832402 0.412093" pos="1.22108 -0.310756 2.17149" quat="-0.992247 0 0 0.124279" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_45" size="0.01 0.0832402 0.412093" pos="1.25119 -0.148715 2.17149" quat="-0.998251 0 0 0.0591173" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_46" size="0.01 0.0832402 0.412093" pos="1.2599 0.0158707 2.17149" quat="-0.99998 0 0 -0.00629803" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_47" size="0.01 0.0832402 0.0145926" pos="1.24705 0.180185 1.77399" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_48" size="0.01 0.0832402 0.3475" pos="1.24705 0.180185 2.23609" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_49" size="0.01 0.0307229 0.005" pos="1.25456 0.128207 1.79359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_50" size="0.01 0.0307229 0.005" pos="1.23954 0.232162 1.79359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_51" size="0.01 0.0237665 0.005" pos="1.25555 0.121322 1.80359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_52" size="0.01 0.0237665 0.005" pos="1.23854 0.239047 1.80359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_53" size="0.01 0.0199695 0.005" pos="1.2561 0.117564 1.81359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_54" size="0.01 0.0199695 0.005" pos="1.238 0.242805 1.81359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_55" size="0.01 0.0177716 0.005" pos="1.25641 0.115389 1.82359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_56" size="0.01 0.0177716 0.005" pos="1.23769 0.244981 1.82359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_57" size="0.01 0.0167454 0.005" pos="1.25656 0.114374 1.83359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_58" size="0.01 0.0167454 0.005" pos="1.23754 0.245996 1.83359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_59" size="0.01 0.0167454 0.005" pos="1.25656 0.114374 1.84359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_60" size="0.01 0.0167454 0.005" pos="1.23754 0.245996 1.84359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_61" size="0.01 0.0177716 0.005" pos="1.25641 0.115389 1.85359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_62" size="0.01 0.0177716 0.005" pos="1.23769 0.244981 1.85359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_63" size="0.01 0.0199695 0.005" pos="1.2561 0.117564 1.86359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_64" size="0.01 0.0199695 0.005" pos="1.238 0.242805 1.86359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_65" size="0.01 0.0237665 0.005" pos="1.25555 0.121322 1.87359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_66" size="0.01 0.0237665 0.005" pos="1.23854 0.239047 1.87359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_67" size="0.01 0.0307229 0.005" pos="1.25456 0.128207 1.88359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <geom name="wall_68" size="0.01 0.0307229 0.005" pos="1.23954 0.232162 1.88359" quat="0.997427 0 0 0.0716864" type="box" contype="0" conaffinity="3" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.42 0.45 0.5 1"/>
    <site name="weld_0_2" size="0.057" pos="-0.906 -0.302 1.95746" quat="0.790439 0.182537 -0.131565 -0.569716" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_0_3" size="0.057" pos="-0.906 0 1.98062" quat="0.690901 0.15052 -0.15052 -0.690901" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_0_4" size="0.057" pos="-0.906 0.302 1.95746" quat="0.569716 0.131565 -0.182537 -0.790439" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_1_1" size="0.057" pos="-0.604 -0.604 2.00351" quat="0.905186 0.184908 -0.0765916 -0.37494" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_1_2" size="0.057" pos="-0.604 -0.302 2.07067" quat="0.840105 0.133528 -0.082525 -0.519214" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_1_3" size="0.057" pos="-0.604 0 2.09257" quat="0.700139 0.0990227 -0.0990227 -0.700139" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_1_4" size="0.057" pos="-0.604 0.302 2.07067" quat="0.519214 0.082525 -0.133528 -0.840105" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_1_5" size="0.057" pos="-0.604 0.604 2.00351" quat="-0.37494 -0.0765916 0.184908 0.905186" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_2_0" size="0.057" pos="-0.302 -0.906 1.95746" quat="0.961775 0.222104 -0.0360426 -0.156075" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_2_1" size="0.057" pos="-0.302 -0.604 2.07067" quat="0.961184 0.152773 -0.0360647 -0.226905" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_2_2" size="0.057" pos="-0.302 -0.302 2.13571" quat="0.919384 0.0910265 -0.0377044 -0.380821" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_2_3" size="0.057" pos="-0.302 0 2.15696" quat="0.705397 0.0491423 -0.0491423 -0.705397" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_2_4" size="0.057" pos="-0.302 0.302 2.13571" quat="-0.380821 -0.0377044 0.0910265 0.919384" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_2_5" size="0.057" pos="-0.302 0.604 2.07067" quat="-0.226905 -0.0360647 0.152773 0.961184" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_2_6" size="0.057" pos="-0.302 0.906 1.95746" quat="-0.156075 -0.0360426 0.222104 0.961775" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_3_0" size="0.057" pos="0 -0.906 1.98062" quat="0.977081 0.212868 0 0" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_3_1" size="0.057" pos="0 -0.604 2.09257" quat="0.990146 0.140039 0 0" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_3_2" size="0.057" pos="0 -0.302 2.15696" quat="0.997582 0.0694977 0 0" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_3_3" size="0.057" pos="0 0 2.178" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_3_4" size="0.057" pos="0 0.302 2.15696" quat="0 0 0.0694977 0.997582" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_3_5" size="0.057" pos="0 0.604 2.09257" quat="0 0 0.140039 0.990146" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_3_6" size="0.057" pos="0 0.906 1.98062" quat="0 0 0.212868 0.977081" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_4_0" size="0.057" pos="0.302 -0.906 1.95746" quat="0.961775 0.222104 0.0360426 0.156075" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_4_1" size="0.057" pos="0.302 -0.604 2.07067" quat="0.961184 0.152773 0.0360647 0.226905" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_4_2" size="0.057" pos="0.302 -0.302 2.13571" quat="0.919384 0.0910265 0.0377044 0.380821" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_4_3" size="0.057" pos="0.302 0 2.15696" quat="0.705397 0.0491423 0.0491423 0.705397" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_4_4" size="0.057" pos="0.302 0.302 2.13571" quat="0.380821 0.0377044 0.0910265 0.919384" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_4_5" size="0.057" pos="0.302 0.604 2.07067" quat="0.226905 0.0360647 0.152773 0.961184" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_4_6" size="0.057" pos="0.302 0.906 1.95746" quat="0.156075 0.0360426 0.222104 0.961775" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_5_1" size="0.057" pos="0.604 -0.604 2.00351" quat="0.905186 0.184908 0.0765916 0.37494" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_5_2" size="0.057" pos="0.604 -0.302 2.07067" quat="0.840105 0.133528 0.082525 0.519214" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_5_3" size="0.057" pos="0.604 0 2.09257" quat="0.700139 0.0990227 0.0990227 0.700139" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_5_4" size="0.057" pos="0.604 0.302 2.07067" quat="0.519214 0.082525 0.133528 0.840105" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_5_5" size="0.057" pos="0.604 0.604 2.00351" quat="0.37494 0.0765916 0.184908 0.905186" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_6_2" size="0.057" pos="0.906 -0.302 1.95746" quat="0.790439 0.182537 0.131565 0.569716" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_6_3" size="0.057" pos="0.906 0 1.98062" quat="0.690901 0.15052 0.15052 0.690901" group="3" rgba="1 0.2 0.2 0"/>
    <site name="weld_6_4" size="0.057" pos="0.906 0.302 1.95746" quat="0.569716 0.131565 0.182537 0.790439" group="3" rgba="1 0.2 0.2 0"/>
    <site name="access_hole" size="0.05" pos="1.23715 0.178755 1.83859" quat="0.707107 0.101119 -0.699839 0" group="3" rgba="1 1 1 0"/>
    <camera name="overview" quat="0.707107 0 0 0.707107" pos="0.522531 0.0755 3.778"/>
    <frame pos="1.11148 0.160596 1.91256" quat="0.651372 0.383688 -0.332233 -0.56402">
      <body name="worm/tail">
        <inertial pos="0 0 -0.013" mass="0.236185" diaginertia="7.09341e-05 7.94368e-05 0.000114943"/>
        <joint name="worm/root" type="free"/>
        <geom size="0.028 0.026 0.0015" pos="0 0 -0.0015" type="box" conaffinity="0" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.78 0.78 0.8 1" mass="0"/>
        <geom size="0.0015 0.0220462" pos="0 0.02 0.00142576" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
        <geom size="0.0015 0.0151073" pos="-0.022 0.00493091 0.00392576" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
        <geom size="0.01 0.00035" pos="0 -0.03 -0.0153" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
        <geom size="0.003 0.00718401" pos="0 -0.028 -0.0084" quat="0.990067 -0.140595 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
        <geom size="0.0154 0.012 0.01" pos="0 0.004 -0.013" type="box" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
        <site name="worm/tail_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
        <site name="worm/tail_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
        <site name="worm/tail_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
        <site name="worm/tail_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
        <site name="worm/tail_origin" size="0.002" group="3"/>
        <body name="worm/seg1" pos="0 0 0.01">
          <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
          <joint name="worm/j1_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
          <joint name="worm/j1_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
          <joint name="worm/j1_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
          <joint name="worm/j1_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
          <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
          <geom size="0.0015 0.00494342" pos="-0.022 -0.0150691 -0.00464849" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <geom size="0.0015 0.0220462" pos="0 -0.02 -0.00287122" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <geom size="0.0015 0.0200508" pos="0.022 0 -1.97014e-05" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <geom size="0.0015 0.0220462" pos="0 0.02 0.00283181" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <geom size="0.0015 0.00522049" pos="-0.022 0.0147927 0.00462878" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
          <site name="worm/seg1_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
          <site name="worm/seg1_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
          <site name="worm/seg1_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
          <site name="worm/seg1_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
          <body name="worm/seg2" pos="0 0 0.01">
            <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
            <joint name="worm/j2_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
            <joint name="worm/j2_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
            <joint name="worm/j2_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
            <joint name="worm/j2_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
            <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
            <geom size="0.0015 0.0148303" pos="-0.022 -0.00520727 -0.00394546" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <geom size="0.0015 0.0220462" pos="0 -0.02 -0.00146516" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <geom size="0.0015 0.0200508" pos="0.022 0 0.00138635" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <geom size="0.0015 0.0169154" pos="0.00512 0.02 0.00390606" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
            <site name="worm/seg2_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
            <site name="worm/seg2_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
            <site name="worm/seg2_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
            <site name="worm/seg2_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
            <body name="worm/seg3" pos="0 0 0.01">
              <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
              <joint name="worm/j3_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
              <joint name="worm/j3_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
              <joint name="worm/j3_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
              <joint name="worm/j3_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
              <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
              <geom size="0.0015 0.00513074" pos="-0.01688 0.02 -0.00466819" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <geom size="0.0015 0.0200508" pos="-0.022 0 -0.00291062" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <geom size="0.0015 0.0220462" pos="0 -0.02 -5.91041e-05" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <geom size="0.0015 0.0200508" pos="0.022 0 0.00279241" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <geom size="0.0015 0.00604465" pos="0.015968 0.02 0.00460908" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
              <site name="worm/seg3_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
              <site name="worm/seg3_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
              <site name="worm/seg3_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
              <site name="worm/seg3_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
              <body name="worm/seg4" pos="0 0 0.01">
                <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                <joint name="worm/j4_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                <joint name="worm/j4_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                <joint name="worm/j4_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                <joint name="worm/j4_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                <geom size="0.0015 0.0160015" pos="-0.006032 0.02 -0.00396516" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <geom size="0.0015 0.0200508" pos="-0.022 0 -0.00150456" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <geom size="0.0015 0.0220462" pos="0 -0.02 0.00134695" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <geom size="0.0015 0.0156615" pos="0.022 -0.00437818 0.00388635" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                <site name="worm/seg4_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                <site name="worm/seg4_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                <site name="worm/seg4_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                <site name="worm/seg4_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                <body name="worm/seg5" pos="0 0 0.01">
                  <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                  <joint name="worm/j5_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                  <joint name="worm/j5_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                  <joint name="worm/j5_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                  <joint name="worm/j5_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                  <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                  <geom size="0.0015 0.00438929" pos="0.022 0.0156218 -0.00468789" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <geom size="0.0015 0.0220462" pos="0 0.02 -0.00295002" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <geom size="0.0015 0.0200508" pos="-0.022 0 -9.85068e-05" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <geom size="0.0015 0.0220462" pos="0 -0.02 0.00275301" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <geom size="0.0015 0.00577462" pos="0.022 -0.01424 0.00458938" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                  <site name="worm/seg5_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                  <site name="worm/seg5_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                  <site name="worm/seg5_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                  <site name="worm/seg5_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                  <body name="worm/seg6" pos="0 0 0.01">
                    <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                    <joint name="worm/j6_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                    <joint name="worm/j6_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                    <joint name="worm/j6_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                    <joint name="worm/j6_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                    <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                    <geom size="0.0015 0.0142761" pos="0.022 0.00576 -0.00398486" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <geom size="0.0015 0.0220462" pos="0 0.02 -0.00154397" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <geom size="0.0015 0.0200508" pos="-0.022 0 0.00130755" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <geom size="0.0015 0.0175247" pos="-0.004512 -0.02 0.00386665" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                    <site name="worm/seg6_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                    <site name="worm/seg6_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                    <site name="worm/seg6_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                    <site name="worm/seg6_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                    <body name="worm/seg7" pos="0 0 0.01">
                      <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                      <joint name="worm/j7_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                      <joint name="worm/j7_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                      <joint name="worm/j7_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                      <joint name="worm/j7_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                      <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                      <geom size="0.0015 0.00452147" pos="0.017488 -0.02 -0.00470759" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <geom size="0.0015 0.0200508" pos="0.022 0 -0.00298942" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <geom size="0.0015 0.0220462" pos="0 0.02 -0.00013791" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <geom size="0.0015 0.0200508" pos="-0.022 0 0.0027136" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <geom size="0.0015 0.00665393" pos="-0.01536 -0.02 0.00456968" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                      <site name="worm/seg7_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                      <site name="worm/seg7_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                      <site name="worm/seg7_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                      <site name="worm/seg7_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                      <body name="worm/seg8" pos="0 0 0.01">
                        <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                        <joint name="worm/j8_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                        <joint name="worm/j8_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                        <joint name="worm/j8_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                        <joint name="worm/j8_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                        <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                        <geom size="0.0015 0.0153922" pos="0.00664 -0.02 -0.00400456" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <geom size="0.0015 0.0200508" pos="0.022 0 -0.00158337" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <geom size="0.0015 0.0220462" pos="0 0.02 0.00126815" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <geom size="0.0015 0.0162156" pos="-0.022 0.00382545 0.00384695" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                        <site name="worm/seg8_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                        <site name="worm/seg8_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                        <site name="worm/seg8_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                        <site name="worm/seg8_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                        <body name="worm/seg9" pos="0 0 0.01">
                          <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                          <joint name="worm/j9_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                          <joint name="worm/j9_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                          <joint name="worm/j9_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                          <joint name="worm/j9_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                          <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                          <geom size="0.0015 0.00383516" pos="-0.022 -0.0161745 -0.00472729" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <geom size="0.0015 0.0220462" pos="0 -0.02 -0.00302883" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <geom size="0.0015 0.0200508" pos="0.022 0 -0.000177312" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <geom size="0.0015 0.0220462" pos="0 0.02 0.0026742" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <geom size="0.0015 0.00632875" pos="-0.022 0.0136873 0.00454998" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                          <site name="worm/seg9_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                          <site name="worm/seg9_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                          <site name="worm/seg9_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                          <site name="worm/seg9_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                          <body name="worm/seg10" pos="0 0 0.01">
                            <inertial pos="0 0 0" mass="0.00817289" diaginertia="2.29944e-06 2.64244e-06 4.80566e-06"/>
                            <joint name="worm/j10_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                            <joint name="worm/j10_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                            <joint name="worm/j10_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                            <joint name="worm/j10_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                            <geom size="0.0235 0.0215 0.0015" type="box" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.5 0.5 0.9 0.3"/>
                            <geom size="0.0015 0.013722" pos="-0.022 -0.00631273 -0.00402426" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                            <geom size="0.0015 0.0220462" pos="0 -0.02 -0.00162277" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                            <geom size="0.0015 0.0200508" pos="0.022 0 0.00122874" quat="0.681503 0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                            <geom size="0.0015 0.018134" pos="0.003904 0.02 0.00382725" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                            <site name="worm/seg10_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                            <site name="worm/seg10_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                            <site name="worm/seg10_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                            <site name="worm/seg10_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                            <body name="worm/head" pos="0 0 0.01">
                              <inertial pos="0 0 0.013" mass="0.222086" diaginertia="6.54727e-05 7.33207e-05 0.000106093"/>
                              <joint name="worm/j11_pitch" stiffness="6.06626" damping="0.00522877" pos="0 0 -0.005" axis="1 0 0"/>
                              <joint name="worm/j11_yaw" stiffness="6.14184" damping="0.00564001" pos="0 0 -0.005" axis="0 1 0"/>
                              <joint name="worm/j11_twist" stiffness="7.01592" damping="0.00812919" pos="0 0 -0.005"/>
                              <joint name="worm/j11_axial" type="slide" stiffness="9751.1" springref="0.00157273" damping="12.4981"/>
                              <geom size="0.0015 0.00391219" pos="-0.018096 0.02 -0.00474699" quat="0.68386 0 0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                              <geom size="0.0015 0.0200508" pos="-0.022 0 -0.00306823" quat="0.681503 -0.731815 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                              <geom size="0.0015 0.0126986" pos="-0.009328 -0.02 -0.000821236" quat="0.68386 0 -0.729613 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.62 0.64 0.68 1" mass="0"/>
                              <geom size="0.028 0.026 0.0015" pos="0 0 0.0015" type="box" conaffinity="0" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" rgba="0.78 0.78 0.8 1" mass="0"/>
                              <geom size="0.0055 0.0125" pos="-0.0132 0.012 0.0155" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                              <geom size="0.004 0.003" pos="-0.0132 0.012 0.031" type="cylinder" contype="0" conaffinity="0" rgba="0.78 0.78 0.8 1" mass="0"/>
                              <geom size="0.0055 0.0125" pos="-0.0132 -0.012 0.0155" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                              <geom size="0.004 0.003" pos="-0.0132 -0.012 0.031" type="cylinder" contype="0" conaffinity="0" rgba="0.78 0.78 0.8 1" mass="0"/>
                              <geom size="0.0055 0.0125" pos="0.0132 -0.012 0.0155" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                              <geom size="0.004 0.003" pos="0.0132 -0.012 0.031" type="cylinder" contype="0" conaffinity="0" rgba="0.78 0.78 0.8 1" mass="0"/>
                              <geom size="0.0055 0.0125" pos="0.0132 0.012 0.0155" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                              <geom size="0.004 0.003" pos="0.0132 0.012 0.031" type="cylinder" contype="0" conaffinity="0" rgba="0.78 0.78 0.8 1" mass="0"/>
                              <geom size="0.01 0.00035" pos="0 -0.03 0.0153" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                              <geom size="0.003 0.00718401" pos="0 -0.028 0.0084" quat="0.140595 -0.990067 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                              <geom size="0.008 0.006 0.008" pos="0 0.028 0.015" type="box" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
                              <site name="worm/head_c1" size="0.0015" pos="-0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                              <site name="worm/head_c2" size="0.0015" pos="-0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                              <site name="worm/head_c3" size="0.0015" pos="0.022 -0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                              <site name="worm/head_c4" size="0.0015" pos="0.022 0.02 0" group="3" rgba="0.9 0.3 0.2 1"/>
                              <site name="worm/head_origin" size="0.002" group="3"/>
                              <camera name="worm/head_camera" quat="0 0 0.984808 0.173648" pos="0 0.028 0.024" fovy="70"/>
                              <light name="worm/head_lamp" castshadow="false" pos="0 0.032 0.024" dir="0 -0.34202 0.939693" cutoff="50" exponent="4" diffuse="0.9 0.9 0.85"/>
                              <body name="worm/reel1_drum" pos="-0.022 0.02 0.06">
                                <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
                                <joint name="worm/reel1_wind" type="slide" armature="0.01"/>
                                <site name="worm/reel1_end" size="0.001" group="3"/>
                              </body>
                              <body name="worm/reel2_drum" pos="-0.022 -0.02 0.06">
                                <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
                                <joint name="worm/reel2_wind" type="slide" armature="0.01"/>
                                <site name="worm/reel2_end" size="0.001" group="3"/>
                              </body>
                              <body name="worm/reel3_drum" pos="0.022 -0.02 0.06">
                                <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
                                <joint name="worm/reel3_wind" type="slide" armature="0.01"/>
                                <site name="worm/reel3_end" size="0.001" group="3"/>
                              </body>
                              <body name="worm/reel4_drum" pos="0.022 0.02 0.06">
                                <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
                                <joint name="worm/reel4_wind" type="slide" armature="0.01"/>
                                <site name="worm/reel4_end" size="0.001" group="3"/>
                              </body>
                              <body name="worm/head_tab0" pos="0 -0.03 0.0253">
                                <inertial pos="0 0 0.00685" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                                <joint name="worm/head_tab0_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="1 0 0" limited="true"/>
                                <geom size="0.00225 0.00035 0.01185" pos="0 0 0.00685" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                                <geom size="0.01 0.00475" pos="0 -0.0051 0.0137" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                                <body name="worm/head_magnet0" pos="0 -0.00535 0.0137">
                                  <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                  <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                  <geom size="0.0015" pos="0.0055 -0.0035 0" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="-0.00275 -0.0035 0.00476314" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="-0.00275 -0.0035 -0.00476314" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                </body>
                              </body>
                              <body name="worm/head_tab1" pos="0.00951057 -0.03 0.0183902">
                                <inertial pos="0.00651474 0 0.00211677" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                                <joint name="worm/head_tab1_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="0.309017 0 -0.951057" limited="true"/>
                                <geom size="0.00225 0.00035 0.01185" pos="0.00651474 0 0.00211677" quat="0.809017 0 0.587785 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                                <geom size="0.01 0.00475" pos="0.0130295 -0.0051 0.00423353" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                                <body name="worm/head_magnet1" pos="0.0130295 -0.00535 0.00423353">
                                  <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                  <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                  <geom size="0.0015" pos="0.00169959 -0.0035 0.00523081" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="-0.00537981 -0.0035 -0.00114351" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="0.00368022 -0.0035 -0.0040873" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                </body>
                              </body>
                              <body name="worm/head_tab2" pos="0.00587785 -0.03 0.00720983">
                                <inertial pos="0.00402633 0 -0.00554177" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                                <joint name="worm/head_tab2_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-0.809017 0 -0.587785" limited="true"/>
                                <geom size="0.00225 0.00035 0.01185" pos="0.00402633 0 -0.00554177" quat="0.309017 0 0.951057 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                                <geom size="0.01 0.00475" pos="0.00805266 -0.0051 -0.0110835" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                                <body name="worm/head_magnet2" pos="0.00805266 -0.00535 -0.0110835">
                                  <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                  <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                  <geom size="0.0015" pos="-0.00444959 -0.0035 0.00323282" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="-0.000574907 -0.0035 -0.00546987" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="0.0050245 -0.0035 0.00223705" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                </body>
                              </body>
                              <body name="worm/head_tab3" pos="-0.00587785 -0.03 0.00720983">
                                <inertial pos="-0.00402633 0 -0.00554177" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                                <joint name="worm/head_tab3_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-0.809017 0 0.587785" limited="true"/>
                                <geom size="0.00225 0.00035 0.01185" pos="-0.00402633 0 -0.00554177" quat="-0.309017 0 0.951057 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                                <geom size="0.01 0.00475" pos="-0.00805266 -0.0051 -0.0110835" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                                <body name="worm/head_magnet3" pos="-0.00805266 -0.00535 -0.0110835">
                                  <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                  <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                  <geom size="0.0015" pos="-0.00444959 -0.0035 -0.00323282" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="0.0050245 -0.0035 -0.00223705" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="-0.000574907 -0.0035 0.00546987" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                </body>
                              </body>
                              <body name="worm/head_tab4" pos="-0.00951057 -0.03 0.0183902">
                                <inertial pos="-0.00651474 0 0.00211677" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
                                <joint name="worm/head_tab4_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="0.309017 0 0.951057" limited="true"/>
                                <geom size="0.00225 0.00035 0.01185" pos="-0.00651474 0 0.00211677" quat="-0.809017 0 0.587785 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
                                <geom size="0.01 0.00475" pos="-0.0130295 -0.0051 0.00423353" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
                                <body name="worm/head_magnet4" pos="-0.0130295 -0.00535 0.00423353">
                                  <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
                                  <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
                                  <geom size="0.0015" pos="0.00169959 -0.0035 -0.00523081" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="0.00368022 -0.0035 0.0040873" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                  <geom size="0.0015" pos="-0.00537981 -0.0035 0.00114351" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="worm/tail_tab0" pos="0 -0.03 -0.0253">
          <inertial pos="0 0 -0.00685" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
          <joint name="worm/tail_tab0_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-1 0 0" limited="true"/>
          <geom size="0.00225 0.00035 0.01185" pos="0 0 -0.00685" quat="0 0 1 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
          <geom size="0.01 0.00475" pos="0 -0.0051 -0.0137" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
          <body name="worm/tail_magnet0" pos="0 -0.00535 -0.0137">
            <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
            <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
            <geom size="0.0015" pos="0.0055 -0.0035 0" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="-0.00275 -0.0035 0.00476314" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="-0.00275 -0.0035 -0.00476314" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          </body>
        </body>
        <body name="worm/tail_tab1" pos="0.00951057 -0.03 -0.0183902">
          <inertial pos="0.00651474 0 -0.00211677" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
          <joint name="worm/tail_tab1_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-0.309017 0 -0.951057" limited="true"/>
          <geom size="0.00225 0.00035 0.01185" pos="0.00651474 0 -0.00211677" quat="0.587785 0 0.809017 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
          <geom size="0.01 0.00475" pos="0.0130295 -0.0051 -0.00423353" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
          <body name="worm/tail_magnet1" pos="0.0130295 -0.00535 -0.00423353">
            <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
            <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
            <geom size="0.0015" pos="0.00169959 -0.0035 0.00523081" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="-0.00537981 -0.0035 -0.00114351" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="0.00368022 -0.0035 -0.0040873" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          </body>
        </body>
        <body name="worm/tail_tab2" pos="0.00587785 -0.03 -0.00720983">
          <inertial pos="0.00402633 0 0.00554177" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
          <joint name="worm/tail_tab2_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="0.809017 0 -0.587785" limited="true"/>
          <geom size="0.00225 0.00035 0.01185" pos="0.00402633 0 0.00554177" quat="0.951057 0 0.309017 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
          <geom size="0.01 0.00475" pos="0.00805266 -0.0051 0.0110835" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
          <body name="worm/tail_magnet2" pos="0.00805266 -0.00535 0.0110835">
            <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
            <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
            <geom size="0.0015" pos="-0.00444959 -0.0035 0.00323282" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="-0.000574907 -0.0035 -0.00546987" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="0.0050245 -0.0035 0.00223705" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          </body>
        </body>
        <body name="worm/tail_tab3" pos="-0.00587785 -0.03 -0.00720983">
          <inertial pos="-0.00402633 0 0.00554177" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
          <joint name="worm/tail_tab3_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="0.809017 0 0.587785" limited="true"/>
          <geom size="0.00225 0.00035 0.01185" pos="-0.00402633 0 0.00554177" quat="0.951057 0 -0.309017 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
          <geom size="0.01 0.00475" pos="-0.00805266 -0.0051 0.0110835" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
          <body name="worm/tail_magnet3" pos="-0.00805266 -0.00535 0.0110835">
            <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
            <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
            <geom size="0.0015" pos="-0.00444959 -0.0035 -0.00323282" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="0.0050245 -0.0035 -0.00223705" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="-0.000574907 -0.0035 0.00546987" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          </body>
        </body>
        <body name="worm/tail_tab4" pos="-0.00951057 -0.03 -0.0183902">
          <inertial pos="-0.00651474 0 -0.00211677" mass="0.001" diaginertia="1.66408e-08 1.66408e-08 1.66408e-08"/>
          <joint name="worm/tail_tab4_bend" stiffness="0.538006" range="-0.610865 0.610865" damping="0.00167237" axis="-0.309017 0 0.951057" limited="true"/>
          <geom size="0.00225 0.00035 0.01185" pos="-0.00651474 0 -0.00211677" quat="0.587785 0 -0.809017 0" type="box" contype="0" conaffinity="0" rgba="0.7 0.72 0.76 1" mass="0"/>
          <geom size="0.01 0.00475" pos="-0.0130295 -0.0051 -0.00423353" quat="0.707107 -0.707107 0 0" type="cylinder" contype="4" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" mass="0"/>
          <body name="worm/tail_magnet4" pos="-0.0130295 -0.00535 -0.00423353">
            <inertial pos="0 0 0" mass="0.012" diaginertia="4e-07 6e-07 4e-07"/>
            <geom size="0.01 0.005" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.85 0.45 0.15 1" mass="0"/>
            <geom size="0.0015" pos="0.00169959 -0.0035 -0.00523081" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="0.00368022 -0.0035 0.0040873" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
            <geom size="0.0015" pos="-0.00537981 -0.0035 0.00114351" contype="2" conaffinity="0" group="3" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" gap="0.004" rgba="0.2 0.2 0.2 1" mass="0"/>
          </body>
        </body>
      </body>
    </frame>
  </worldbody>

  <tendon>
    <spatial name="worm/cable1" group="3" limited="true" range="0 0.17" solreflimit="0.002" solimplimit="0.99 0.999 0.0001" width="0.0006" rgba="0.95 0.95 0.85 1" springlength="0.1873">
      <site site="worm/tail_c1"/>
      <site site="worm/seg1_c1"/>
      <site site="worm/seg2_c1"/>
      <site site="worm/seg3_c1"/>
      <site site="worm/seg4_c1"/>
      <site site="worm/seg5_c1"/>
      <site site="worm/seg6_c1"/>
      <site site="worm/seg7_c1"/>
      <site site="worm/seg8_c1"/>
      <site site="worm/seg9_c1"/>
      <site site="worm/seg10_c1"/>
      <site site="worm/head_c1"/>
      <site site="worm/reel1_end"/>
    </spatial>
    <spatial name="worm/cable2" group="3" limited="true" range="0 0.17" solreflimit="0.002" solimplimit="0.99 0.999 0.0001" width="0.0006" rgba="0.95 0.95 0.85 1" springlength="0.1873">
      <site site="worm/tail_c2"/>
      <site site="worm/seg1_c2"/>
      <site site="worm/seg2_c2"/>
      <site site="worm/seg3_c2"/>
      <site site="worm/seg4_c2"/>
      <site site="worm/seg5_c2"/>
      <site site="worm/seg6_c2"/>
      <site site="worm/seg7_c2"/>
      <site site="worm/seg8_c2"/>
      <site site="worm/seg9_c2"/>
      <site site="worm/seg10_c2"/>
      <site site="worm/head_c2"/>
      <site site="worm/reel2_end"/>
    </spatial>
    <spatial name="worm/cable3" group="3" limited="true" range="0 0.17" solreflimit="0.002" solimplimit="0.99 0.999 0.0001" width="0.0006" rgba="0.95 0.95 0.85 1" springlength="0.1873">
      <site site="worm/tail_c3"/>
      <site site="worm/seg1_c3"/>
      <site site="worm/seg2_c3"/>
      <site site="worm/seg3_c3"/>
      <site site="worm/seg4_c3"/>
      <site site="worm/seg5_c3"/>
      <site site="worm/seg6_c3"/>
      <site site="worm/seg7_c3"/>
      <site site="worm/seg8_c3"/>
      <site site="worm/seg9_c3"/>
      <site site="worm/seg10_c3"/>
      <site site="worm/head_c3"/>
      <site site="worm/reel3_end"/>
    </spatial>
    <spatial name="worm/cable4" group="3" limited="true" range="0 0.17" solreflimit="0.002" solimplimit="0.99 0.999 0.0001" width="0.0006" rgba="0.95 0.95 0.85 1" springlength="0.1873">
      <site site="worm/tail_c4"/>
      <site site="worm/seg1_c4"/>
      <site site="worm/seg2_c4"/>
      <site site="worm/seg3_c4"/>
      <site site="worm/seg4_c4"/>
      <site site="worm/seg5_c4"/>
      <site site="worm/seg6_c4"/>
      <site site="worm/seg7_c4"/>
      <site site="worm/seg8_c4"/>
      <site site="worm/seg9_c4"/>
      <site site="worm/seg10_c4"/>
      <site site="worm/head_c4"/>
      <site site="worm/reel4_end"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="worm/reel1" joint="worm/reel1_wind" ctrlrange="-55 29" ctrllimited="true" forcelimited="true" forcerange="-0.08 0.08" gear="-500" input="pos" biastype="affine" gainprm="0.08" biasprm="0 -0.08 -0.000113137"/>
    <general name="worm/reel2" joint="worm/reel2_wind" ctrlrange="-55 29" ctrllimited="true" forcelimited="true" forcerange="-0.08 0.08" gear="-500" input="pos" biastype="affine" gainprm="0.08" biasprm="0 -0.08 -0.000113137"/>
    <general name="worm/reel3" joint="worm/reel3_wind" ctrlrange="-55 29" ctrllimited="true" forcelimited="true" forcerange="-0.08 0.08" gear="-500" input="pos" biastype="affine" gainprm="0.08" biasprm="0 -0.08 -0.000113137"/>
    <general name="worm/reel4" joint="worm/reel4_wind" ctrlrange="-55 29" ctrllimited="true" forcelimited="true" forcerange="-0.08 0.08" gear="-500" input="pos" biastype="affine" gainprm="0.08" biasprm="0 -0.08 -0.000113137"/>
    <general name="worm/head_magnet0" body="worm/head_magnet0" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/head_magnet1" body="worm/head_magnet1" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/head_magnet2" body="worm/head_magnet2" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/head_magnet3" body="worm/head_magnet3" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/head_magnet4" body="worm/head_magnet4" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/tail_magnet0" body="worm/tail_magnet0" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/tail_magnet1" body="worm/tail_magnet1" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/tail_magnet2" body="worm/tail_magnet2" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/tail_magnet3" body="worm/tail_magnet3" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
    <general name="worm/tail_magnet4" body="worm/tail_magnet4" ctrlrange="0 1" ctrllimited="true" dyntype="filterexact" dynprm="0.004" gainprm="12.8"/>
  </actuator>

  <sensor>

    <tendonpos tendon="worm/cable1" name="worm/cable1_length"/>

    <actuatorfrc actuator="worm/reel1" name="worm/reel1_torque"/>

    <tendonpos tendon="worm/cable2" name="worm/cable2_length"/>

    <actuatorfrc actuator="worm/reel2" name="worm/reel2_torque"/>

    <tendonpos tendon="worm/cable3" name="worm/cable3_length"/>

    <actuatorfrc actuator="worm/reel3" name="worm/reel3_torque"/>

    <tendonpos tendon="worm/cable4" name="worm/cable4_length"/>

    <actuatorfrc actuator="worm/reel4" name="worm/reel4_torque"/>
    <framepos objtype="site" objname="worm/head_origin" reftype="site" refname="worm/tail_origin" name="worm/head_pos"/>
    <framequat objtype="site" objname="worm/head_origin" reftype="site" refname="worm/tail_origin" name="worm/head_quat"/>
    <accelerometer site="worm/tail_origin" name="worm/tail_accel"/>
    <gyro site="worm/tail_origin" name="worm/tail_gyro"/>
    <accelerometer site="worm/head_origin" name="worm/head_accel"/>
    <gyro site="worm/head_origin" name="worm/head_gyro"/>
  </sensor>
</mujoco>
