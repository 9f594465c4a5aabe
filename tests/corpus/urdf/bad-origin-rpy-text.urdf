<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <origin rpy="a b c"/>
      <geometry>
        <sphere radius="0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
