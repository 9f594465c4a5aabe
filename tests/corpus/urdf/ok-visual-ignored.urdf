<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <visual>
      <geometry>
        <box size="abc"/>
      </geometry>
    </visual>
    <collision>
      <geometry>
        <sphere radius="0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
