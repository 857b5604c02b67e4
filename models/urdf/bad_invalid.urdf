<?xml version="1.0"?>
<!-- Bad input: well-formed XML, but the joint's child link does not exist. -->
<robot name="invalid">
  <link name="base">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="hip" type="fixed">
    <parent link="base"/>
    <child link="nowhere"/>
  </joint>
</robot>
