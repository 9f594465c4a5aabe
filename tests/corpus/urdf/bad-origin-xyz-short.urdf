<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <origin xyz="1 2"/>
      <geometry>
        <sphere radius="0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
