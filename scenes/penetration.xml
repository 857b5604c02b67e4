<!-- Penetration experiment of the seed paper's Fig. 1C: a horizontal plate driven straight down into
     a bed of poppy seeds at constant slow speed by a velocity servo. The app terradyn_penetration
     embeds this scene and overrides the medium's phi per run.

     The bed: the plane "bed" marks the free surface (z = 0). It is visual only (contype 0,
     conaffinity 0) so that the plate feels the granular force and not a rigid contact; a rigid floor
     lies 30 cm below, deeper than the plate ever goes. -->
<mujoco model="penetration">
  <compiler angle="degree"/>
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
      </instance>
    </plugin>
  </extension>

  <asset>
    <texture name="grains" type="2d" builtin="flat" rgb1="0.62 0.56 0.45" rgb2="0.45 0.40 0.32"
             mark="random" random="0.25" markrgb="0.35 0.3 0.25" width="512" height="512"/>
    <material name="grains" texture="grains" texrepeat="8 8"/>
  </asset>

  <worldbody>
    <light pos="0 0 1" dir="0 0 -1"/>
    <geom name="bed" type="plane" size="0.3 0.3 0.01" material="grains" contype="0"
          conaffinity="0"/>
    <geom name="floor" type="box" pos="0 0 -0.31" size="0.3 0.3 0.01" rgba="0.3 0.3 0.3 1"/>
    <!-- Plate: 5 cm x 5 cm, 3 mm thick (assumed: the seed paper does not give the plate size).
         Its bottom face starts 5 mm above the surface. -->
    <body name="plate" pos="0 0 0.0065">
      <plugin instance="bed"/>
      <joint name="plate_z" type="slide" axis="0 0 1"/>
      <geom name="plate" type="box" size="0.025 0.025 0.0015" mass="0.1" rgba="0.2 0.4 0.8 1"/>
    </body>
  </worldbody>

  <actuator>
    <!-- Velocity servo: ctrl is the plate's vertical speed (m/s, negative = down). kv is large so
         that the tracking error kv^-1 F stays below 0.1 mm/s at 30 N. -->
    <velocity name="plate_speed" joint="plate_z" kv="300000" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
