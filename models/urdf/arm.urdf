<?xml version="1.0"?>
<!-- Test robot: a fixed-base arm (its root link is "world", MuJoCo's world) with a gripper whose
     second finger mimics the first (converted to an equality constraint, no actuator), and a
     planar joint (two slides and a hinge, no actuator). -->
<robot name="arm">
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0.2"/>
  </joint>
  <link name="pedestal">
    <inertial><mass value="2"/><inertia ixx="1e-2" ixy="0" ixz="0" iyy="1e-2" iyz="0" izz="1e-2"/></inertial>
    <collision><geometry><cylinder radius="0.03" length="0.1"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="pedestal"/>
    <child link="hand"/>
    <origin xyz="0 0 -0.08"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="5" velocity="3"/>
  </joint>
  <link name="hand">
    <inertial><mass value="0.2"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><geometry><box size="0.06 0.02 0.02"/></geometry></collision>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="hand"/>
    <child link="finger_left"/>
    <origin xyz="0.02 0 -0.02"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.01" effort="10" velocity="0.1"/>
  </joint>
  <link name="finger_left">
    <inertial><mass value="0.02"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><geometry><box size="0.005 0.01 0.02"/></geometry></collision>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="hand"/>
    <child link="finger_right"/>
    <origin xyz="-0.02 0 -0.02"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.01" effort="10" velocity="0.1"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="finger_right">
    <inertial><mass value="0.02"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><geometry><box size="0.005 0.01 0.02"/></geometry></collision>
  </link>
  <joint name="slider" type="planar">
    <parent link="pedestal"/>
    <child link="puck"/>
    <origin xyz="0.1 0 -0.05"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="puck">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
</robot>
