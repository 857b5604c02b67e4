<!-- SandBot (Li, Umbanhowar, Komsuoglu, Koditschek & Goldman, PNAS 106:3029 (2009); seed
     paper Fig. 2): a 30 cm, 2.3 kg hexapod with six c-shaped legs on hip motors, walking in an
     alternating tripod (L1 R2 L3 against R1 L2 R3). Physics reference, section 8. Static MJCF: the
     sweeps vary only phi and the clock, and <replicate> builds each c-leg from one box, so no
     generator is needed.

     Stated by the papers: body length 30 cm, total mass 2.3 kg, six c-legs, one motor per hip,
     alternating tripod. Everything else is an assumption (RHex-class, scaled to 30 cm), chosen
     before any sweep and not tuned to the results; terradyn_sandbot's sensitivity mode varies the
     ones that matter:

     - Chassis: a box 30 x 10 x 4 cm, 1.94 kg (the rest of the 2.3 kg is in the legs), hips at its
       mid-height (so the belly is 2 cm below the hips).
     - Hips: front and rear at x = +-12 cm, middle at x = 0. Front and rear legs turn in the planes
       y = +-6.5 cm, 5 mm outside the chassis; the middle legs in y = +-9 cm, so that a middle leg
       never sweeps through the plane of its neighbours (their circles overlap in x: the hip
       spacing, 12 cm, is less than twice a leg's reach, 7 cm). Legs do not collide with each other or with
       the chassis.
     - C-legs: a half circle of radius R = 3.5 cm (hip-to-tip reach 2R = 7 cm), 2 cm wide, 3 mm
       thick, 60 g each, made of 12 thin boxes (15 degrees each, tiling the mid-surface exactly):
       thin curved plates, so that Li 2013's plate coefficients (model rft) apply to both faces. At
       hip angle 0 the leg hangs straight down (tip 2R below the hip) and bulges towards the rear
       (-x), so that it meets the ground with its convex side as it swings down from the front, as
       RHex's legs do.
     - Hip angle: positive about +y, which turns the bottom of a hanging leg backwards and pushes
       the robot along +x (forward). The legs turn continuously (no joint limit).
     - Hip servos: position actuators, kp = 20 N m/rad, kv = 0.5 N m s/rad, no torque limit (the
       real motors' limits were not recovered); joint armature 1e-4 kg m^2 (motor and gearbox
       inertia seen at the leg), no joint damping. kp keeps the tracking error under 0.05 rad at
       every omega of the sweep (4-28 rad/s) with the robot's weight on one tripod (RMS hip torque
       0.2-1.9 N m); kv/kp = 25 ms is short against the shortest fast phase (0.11 s at
       omega = 28 rad/s), and with integrator="implicitfast" the actuator's damping is integrated
       implicitly, so kv adds no time-step limit. The clock (apps/sandbot/sandbot_clock.h) sets
       ctrl = theta_ref + (kv / kp) dtheta_ref/dt, so that the torque is
       kp (theta_ref - theta) + kv (dtheta_ref/dt - dtheta/dt): the servo tracks angle and rate.
       Where the clock's rate jumps (stance to fast phase and back) the kv term gives a torque
       spike of kv times the jump (up to 20 N m for under a millisecond at omega = 28 rad/s).

     The model has no ground and no granular forces: scenes/sandbot.xml puts it on a bed of poppy
     seeds and tags its legs and chassis for terradyn.granular. Collision classes: robot geoms
     (contype 2, conaffinity 1) touch only geoms with contype 1 / conaffinity 2 (a rigid floor). -->
<mujoco model="sandbot">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.001" integrator="implicitfast"/>

  <default>
    <default class="sandbot">
      <geom contype="2" conaffinity="1" friction="0.6" rgba="0.25 0.25 0.28 1"/>
      <joint type="hinge" axis="0 1 0" armature="0.0001" damping="0"/>
      <position kp="20" kv="0.5"/>
      <!-- One of the 12 boxes of a c-leg, placed for the first 15-degree step of the arc (centre
           angle 7.5 degrees from the hip end, on a circle of radius R = 3.5 cm about the arc's
           centre); <replicate> turns 11 more copies about that centre. Half-length R tan(7.5),
           half-width 1 cm, half-thickness 1.5 mm, 5 g. -->
      <default class="c_leg">
        <geom type="box" size="0.0046078 0.01 0.0015" pos="-0.0045684 0 0.0347006"
              euler="0 -7.5 0" mass="0.005" rgba="0.85 0.45 0.1 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="sandbot" pos="0 0 0.08" childclass="sandbot">
      <freejoint name="root"/>
      <geom name="chassis" type="box" size="0.15 0.05 0.02" mass="1.94"
            rgba="0.2 0.35 0.6 1"/>

      <!-- Left legs (+y). -->
      <body name="L1" pos="0.12 0.065 0">
        <joint name="hip_L1"/>
        <frame pos="0 0 -0.035">
          <replicate count="12" euler="0 -15 0"><geom class="c_leg"/></replicate>
        </frame>
      </body>
      <body name="L2" pos="0 0.09 0">
        <joint name="hip_L2"/>
        <frame pos="0 0 -0.035">
          <replicate count="12" euler="0 -15 0"><geom class="c_leg"/></replicate>
        </frame>
      </body>
      <body name="L3" pos="-0.12 0.065 0">
        <joint name="hip_L3"/>
        <frame pos="0 0 -0.035">
          <replicate count="12" euler="0 -15 0"><geom class="c_leg"/></replicate>
        </frame>
      </body>

      <!-- Right legs (-y). -->
      <body name="R1" pos="0.12 -0.065 0">
        <joint name="hip_R1"/>
        <frame pos="0 0 -0.035">
          <replicate count="12" euler="0 -15 0"><geom class="c_leg"/></replicate>
        </frame>
      </body>
      <body name="R2" pos="0 -0.09 0">
        <joint name="hip_R2"/>
        <frame pos="0 0 -0.035">
          <replicate count="12" euler="0 -15 0"><geom class="c_leg"/></replicate>
        </frame>
      </body>
      <body name="R3" pos="-0.12 -0.065 0">
        <joint name="hip_R3"/>
        <frame pos="0 0 -0.035">
          <replicate count="12" euler="0 -15 0"><geom class="c_leg"/></replicate>
        </frame>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Hip servos, tripod A (L1 R2 L3) first, then tripod B (R1 L2 R3). -->
    <position name="hip_L1" joint="hip_L1" class="sandbot"/>
    <position name="hip_R2" joint="hip_R2" class="sandbot"/>
    <position name="hip_L3" joint="hip_L3" class="sandbot"/>
    <position name="hip_R1" joint="hip_R1" class="sandbot"/>
    <position name="hip_L2" joint="hip_L2" class="sandbot"/>
    <position name="hip_R3" joint="hip_R3" class="sandbot"/>
  </actuator>
</mujoco>
