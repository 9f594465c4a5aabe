<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <geometry>
        <box size="abc"/>
      </geometry>
    </collision>
  </link>
</robot>
