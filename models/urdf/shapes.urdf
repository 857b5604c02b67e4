<?xml version="1.0"?>
<!-- Test robot for terradyn_urdf: every URDF geometry type (box, cylinder, sphere, STL and OBJ
     meshes, one through package://), every joint type with an actuator (revolute, prismatic,
     continuous), a fixed joint, an inertial with an offset and a rotated frame, a visual-only link
     and a link without an inertial. Units SI. -->
<robot name="shapes">
  <link name="base">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0.5"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <geometry><box size="0.2 0.1 0.04"/></geometry>
      <material name="blue"><color rgba="0.1 0.3 0.9 1"/></material>
    </visual>
    <collision>
      <geometry><box size="0.2 0.1 0.04"/></geometry>
    </collision>
  </link>

  <joint name="hip" type="revolute">
    <parent link="base"/>
    <child link="thigh"/>
    <origin xyz="0.08 0.07 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.5" effort="2.0" velocity="8.0"/>
    <dynamics damping="0.01" friction="0.02"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.03"/>
      <mass value="0.1"/>
      <inertia ixx="4e-5" ixy="0" ixz="0" iyy="4e-5" iyz="0" izz="1e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.03"/>
      <geometry><cylinder radius="0.01" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="knee" type="prismatic">
    <parent link="thigh"/>
    <child link="shin"/>
    <origin xyz="0 0 -0.06"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.02" upper="0.01" effort="20" velocity="0.5"/>
  </joint>
  <link name="shin">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="2e-6"/>
    </inertial>
    <collision>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>

  <joint name="ankle" type="fixed">
    <parent link="shin"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.02" rpy="0 0 1.5707963"/>
  </joint>
  <link name="foot">
    <inertial>
      <mass value="0.03"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
    <collision>
      <geometry><mesh filename="meshes/wedge.stl"/></geometry>
    </collision>
  </link>

  <joint name="wheel_joint" type="continuous">
    <parent link="base"/>
    <child link="wheel"/>
    <origin xyz="-0.08 -0.07 0" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1.0" velocity="10"/>
  </joint>
  <link name="wheel">
    <inertial>
      <mass value="0.08"/>
      <inertia ixx="5e-6" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="5e-6"/>
    </inertial>
    <collision>
      <geometry><mesh filename="package://urdf/meshes/cube.obj" scale="0.5 0.5 0.5"/></geometry>
    </collision>
  </link>

  <!-- Visual only, no inertial: reported, massless. -->
  <joint name="camera_joint" type="fixed">
    <parent link="base"/>
    <child link="camera"/>
    <origin xyz="0.1 0 0.03"/>
  </joint>
  <link name="camera">
    <visual><geometry><box size="0.02 0.02 0.02"/></geometry></visual>
  </link>
</robot>
