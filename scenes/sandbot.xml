<!-- SandBot on a bed of poppy seeds (seed paper Fig. 2B; Li et al., PNAS 106:3029 (2009)). The
     robot is models/sandbot.xml, included; terradyn_sandbot embeds both files, drives the hips with
     two Buehler clocks and overrides phi per run.

     The bed: the plane "bed" marks the free surface (z = 0). It is visual only (contype 0,
     conaffinity 0): the robot feels granular forces, not a rigid contact. A rigid floor lies 20 cm
     below the surface, deeper than a leg reaches (legs dig 5-6 cm), to catch a robot only if the
     model were broken.

     Granular forces: model rft (Li 2013's plate coefficients, with Treers 2021's 3D extension):
     the c-legs are thin curved plates, what those coefficients were fitted to. Tagged: the six legs
     and the chassis. The chassis is tagged because the legs sink 5-6 cm and the chassis centre
     rides only 1-2 cm above the surface, so its belly meets the grains (on loose seeds it is
     submerged by up to 8 mm); untagged, it would pass through the grains unresisted (with it
     untagged the chassis centre sinks 5 mm below the surface at phi 0.58). rft on a closed box is
     the known face-by-face use outside its fit (plugin README), acceptable for belly drag.

     Time step 1 ms, chosen by testing (docs/results.md; terradyn_sandbot's sensitivity mode): no
     NaN or explosion up to 25 ms, but the speed is within 1% of the 0.25 ms value only up to 1 ms
     (2 ms: 2%, 4 ms: 5%, 8 ms: 16% at omega = 28 rad/s; from 16 ms on it turns and digs in
     deeper).

     Rendering (visual only, no effect on the physics): the bed plane is translucent, so that the
     legs below the surface and the plugin's force arrows on them show through it, over the floor
     coloured as deeper grains; the free and tracking cameras look from ahead and to the left.

     regularization_speed: the plugin's default, 1 mm/s, written out. The legs move at 0.1-3 m/s,
     so 0.1, 1 and 10 mm/s give the same walking speed to 0.1%. Standing still on its six legs it
     rests without creep thanks to the plugin's static support (on by default; without it the legs
     chatter on their hinges and the robot slides forward at 4 mm/s:
     tests/sandbot/sandbot_rest_test.cc). -->
<mujoco model="sandbot on poppy seeds">
  <include file="../models/sandbot.xml"/>
  <option timestep="0.001"/>

  <visual>
    <!-- 8 slices per arrow: the ~1000 force arrows cost a third of the default 28's frame time
         on a CPU renderer (SandBot has no round geoms). -->
    <quality numslices="8"/>
    <global azimuth="135" elevation="-22" offwidth="1280" offheight="720"/>
  </visual>

  <extension>
    <plugin plugin="terradyn.granular">
      <instance name="bed">
        <config key="model" value="rft"/>
        <config key="medium" value="poppy_seeds"/>
        <config key="phi" value="0.60"/>
        <config key="surface" value="bed"/>
        <config key="bodies" value="L1 L2 L3 R1 R2 R3 sandbot"/>
        <!-- The plugin's default, set here so that the scene keeps it (see the header). -->
        <config key="regularization_speed" value="0.001"/>
        <!-- Drawing: leg stresses are about 1e3 N/m^2, up to 1e4 (5 cm deep): arrows 1 cm long at
             1e3, purple from 3e3 on. -->
        <config key="draw_stress_max" value="3e3"/>
        <config key="draw_arrow_length" value="0.03"/>
      </instance>
    </plugin>
  </extension>

  <asset>
    <texture name="grains" type="2d" builtin="flat" rgb1="0.62 0.56 0.45" rgb2="0.45 0.40 0.32"
             mark="random" random="0.25" markrgb="0.35 0.3 0.25" width="512" height="512"/>
    <material name="grains" texture="grains" texrepeat="40 30" rgba="1 1 1 0.5"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.75 0.8 0.88" rgb2="0.35 0.4 0.5"
             width="512" height="512"/>
  </asset>

  <worldbody>
    <light pos="0 0 2" dir="0 0 -1"/>
    <geom name="bed" type="plane" pos="0.5 0 0" size="2 1.5 0.01" material="grains" contype="0"
          conaffinity="0"/>
    <!-- Rigid floor (contype 1 / conaffinity 2: touched by the robot's geoms only). -->
    <geom name="floor" type="box" pos="0.5 0 -0.21" size="2 1.5 0.01" rgba="0.36 0.31 0.24 1"
          contype="1" conaffinity="2"/>
  </worldbody>
</mujoco>
