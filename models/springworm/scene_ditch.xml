<mujoco model="springworm_ditch">
  <include file="springworm.xml" />
  <size nkey="1" nuser_geom="1" />
  <statistic extent="0.4" center="0.1 0 0.05" />
  <visual>
    <global offwidth="1280" offheight="960" />
  </visual>
  <asset>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.75 0.82 0.9" rgb2="0.25 0.3 0.38" width="256" height="1536" />
    <texture type="2d" colorspace="auto" name="steel" builtin="checker" rgb1="0.46 0.49 0.53" rgb2="0.4 0.43 0.47" width="256" height="256" />
    <material name="steel" texture="steel" texrepeat="20 20" />
  </asset>
  <worldbody>
    <geom name="ditch_floor" size="2 2 0.05" pos="0 0 -0.04" type="plane" contype="0" conaffinity="11" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" material="steel" />
    <geom name="near" size="0.5945 0.5 0.005" pos="-0.4055 0 -0.005" type="box" contype="0" conaffinity="11" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" material="steel" />
    <geom name="far" size="0.5 0.5 0.005" pos="0.739 0 -0.005" type="box" contype="0" conaffinity="11" group="2" friction="0.6" solref="0.004" solimp="0.95 0.99 0.0002" material="steel" />
    <light name="sun" castshadow="false" pos="0 0 3" dir="0.0993808 0.0496904 -0.993808" ambient="0.3 0.3 0.3" diffuse="0.55 0.55 0.55" type="directional" />
    <light name="key" pos="0.4 -0.6 1.2" dir="-0.26388 0.39582 -0.879599" cutoff="35" diffuse="0.45 0.45 0.45" />
  </worldbody>
  <keyframe>
    <key name="home" act="1 1 1 1 1 1 1 1 1 1" ctrl="0 0 0 0 1 1 1 1 1 1 1 1 1 1" qpos="0 0 0.04035 0.5 0.5 0.5 0.5 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0" />
  </keyframe>
</mujoco>
