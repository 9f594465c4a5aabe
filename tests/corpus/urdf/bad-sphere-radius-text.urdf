<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <geometry>
        <sphere radius="0.2m"/>
      </geometry>
    </collision>
  </link>
</robot>
