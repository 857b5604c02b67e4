<?xml version="1.0"?>
<!-- Test robot: a foot behind a chain of fixed joints (MuJoCo's own URDF reader would merge it into
     the leg and drop its name). The leg is the only link with a movable joint. -->
<robot name="chain">
  <link name="body">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/>
    </inertial>
    <collision><geometry><box size="0.1 0.06 0.03"/></geometry></collision>
  </link>
  <joint name="hip" type="revolute">
    <parent link="body"/>
    <child link="leg"/>
    <origin xyz="0 0 -0.015"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="3" velocity="5"/>
  </joint>
  <link name="leg">
    <inertial>
      <origin xyz="0 0 -0.02"/>
      <mass value="0.05"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-6"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.02"/>
      <geometry><box size="0.01 0.01 0.04"/></geometry>
    </collision>
  </link>
  <joint name="leg_to_ankle" type="fixed">
    <parent link="leg"/>
    <child link="ankle"/>
    <origin xyz="0 0 -0.04"/>
  </joint>
  <!-- No inertial and no geometry: a frame only. -->
  <link name="ankle"/>
  <joint name="ankle_to_foot" type="fixed">
    <parent link="ankle"/>
    <child link="left_foot"/>
    <origin xyz="0 0 -0.005"/>
  </joint>
  <link name="left_foot">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
    <collision><geometry><box size="0.03 0.03 0.01"/></geometry></collision>
  </link>
</robot>
