<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <geometry>
        <box size="0.5 -0.5 0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
