<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <origin xyz="0.1 0 0" rpy="0 0 1.57"/>
      <geometry>
        <sphere radius="0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
