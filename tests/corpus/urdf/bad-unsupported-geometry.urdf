<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <geometry>
        <capsule radius="0.2" length="0.5"/>
      </geometry>
    </collision>
  </link>
</robot>
