<?xml version="1.0"?>
<!-- Test robot: a capsule (a URDF extension urdfdom does not read) on a link without an inertial,
     and an unknown geometry element that cannot be converted. -->
<robot name="capsule">
  <link name="rod">
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963 0"/>
      <geometry><capsule radius="0.01" length="0.1"/></geometry>
    </collision>
    <collision>
      <geometry><torus radius="0.05"/></geometry>
    </collision>
  </link>
</robot>
