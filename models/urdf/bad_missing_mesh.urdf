<?xml version="1.0"?>
<!-- Bad input: the collision mesh file does not exist. -->
<robot name="missing_mesh">
  <link name="base">
    <inertial><mass value="0.3"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><geometry><mesh filename="meshes/does_not_exist.stl"/></geometry></collision>
  </link>
</robot>
