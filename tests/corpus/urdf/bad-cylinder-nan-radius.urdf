<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <geometry>
        <cylinder radius="nan" length="0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
