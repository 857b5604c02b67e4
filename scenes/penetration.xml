<!-- Penetration experiment of the seed paper's Fig. 1C: a horizontal plate driven straight down into
     a bed of poppy seeds at constant slow speed by a velocity servo. The app terradyn_penetration
     embeds this scene and overrides the medium's phi per run.

     The bed: the plane "bed" marks the free surface (z = 0). It is visual only (contype 0,
     conaffinity 0) so that the plate feels the granular force and not a rigid contact; a rigid floor
     lies 30 cm below, deeper than the plate ever goes.

     What it looks like (rendering only; the plugin's medium fills all of z < 0): a bin of grains
     cut open along the plate's mid-plane y = 0, so that a camera in front sees the plate's front
     half and the force arrows under it. The plane "bed" itself is drawn fully transparent. -->
<mujoco model="penetration">
  <compiler angle="degree"/>
  <!-- The free camera (mjv_defaultFreeCamera, `--camera free`) looks at the plate from the front. -->
  <statistic center="0 0 -0.03" extent="0.12"/>
  <visual>
    <global azimuth="65" elevation="-25" offwidth="1280" offheight="720"/>
  </visual>
  <!-- implicitfast integrates the stiff velocity servo implicitly; the plugin's forces are
       integrated explicitly under every integrator. -->
  <option timestep="0.001" integrator="implicitfast"/>

  <extension>
    <plugin plugin="terradyn.granular">
      <instance name="bed">
        <config key="model" value="yield"/>
        <config key="medium" value="poppy_seeds"/>
        <config key="phi" value="0.58"/>
        <config key="surface" value="bed"/>
        <!-- 5 mm, finer than the default for a box (2 cm), only for the drawing: 10 x 10 force
             arrows under the plate. The force on a flat face is exact at any element size. -->
        <config key="element_size" value="0.005"/>
      </instance>
    </plugin>
  </extension>

  <asset>
    <!-- Poppy-seed-sized speckle: one texel is 0.4 mm (16 repeats of 160 texels per metre). -->
    <texture name="grains" type="2d" builtin="flat" rgb1="0.66 0.58 0.46" rgb2="0.66 0.58 0.46"
             mark="random" random="0.45" markrgb="0.50 0.43 0.33" width="160" height="160"/>
    <material name="grains" texture="grains" texrepeat="16 16" texuniform="true"/>
  </asset>

  <worldbody>
    <light pos="0 0 1" dir="0 0 -1"/>
    <light pos="0.2 -1 0.3" dir="-0.2 1 -0.3" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="bed" type="plane" size="0.3 0.3 0.01" rgba="1 1 1 0" contype="0"
          conaffinity="0"/>
    <!-- The grains behind the cut (visual only). -->
    <geom name="bin" type="box" pos="0 0.15 -0.075" size="0.3 0.15 0.075" material="grains"
          contype="0" conaffinity="0"/>
    <geom name="floor" type="box" pos="0 0 -0.31" size="0.3 0.3 0.01" rgba="0.3 0.3 0.3 1"/>
    <!-- Plate: 5 cm x 5 cm, 3 mm thick (assumed: the seed paper does not give the plate size).
         Its bottom face starts 5 mm above the surface. -->
    <body name="plate" pos="0 0 0.0065">
      <plugin instance="bed"/>
      <joint name="plate_z" type="slide" axis="0 0 1"/>
      <geom name="plate" type="box" size="0.025 0.025 0.0015" mass="0.1" rgba="0.15 0.45 1 1"/>
    </body>
  </worldbody>

  <actuator>
    <!-- Velocity servo: ctrl is the plate's vertical speed (m/s, negative = down). kv is large so
         that the tracking error kv^-1 F stays below 0.1 mm/s at 30 N. -->
    <velocity name="plate_speed" joint="plate_z" kv="300000" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
