<?xml version="1.0"?>
<!-- Bad input: not well-formed XML (the <link> element is never closed). -->
<robot name="malformed">
  <link name="base">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
</robot>
