<?xml version="1.0"?>
<robot name="corpus">
  <link name="base
link">
    <collision>
    </collision>
  </link>
</robot>
