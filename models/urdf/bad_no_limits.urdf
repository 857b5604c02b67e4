<?xml version="1.0"?>
<!-- Bad input for position actuators: a revolute joint whose <limit> gives effort and velocity but
     no lower/upper (urdfdom reads them as 0 and 0). Velocity actuators convert it with a warning. -->
<robot name="no_limits">
  <link name="base">
    <inertial><mass value="0.3"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.02"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0.05 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="1" velocity="2"/>
  </joint>
  <link name="arm">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
</robot>
