<?xml version="1.0"?>
<!-- Test robot: one 10 x 10 x 2 cm box of 0.5 kg, no joints. -->
<robot name="box">
  <link name="box">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="4.333e-4" ixy="0" ixz="0" iyy="4.333e-4" iyz="0" izz="8.333e-4"/>
    </inertial>
    <collision><geometry><box size="0.1 0.1 0.02"/></geometry></collision>
  </link>
</robot>
