<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <geometry>
        <box size="0.4 0.4 0.2"/>
      </geometry>
    </collision>
  </link>
  <joint name="j" type="fixed">
    <parent link="base_link"/>
    <child link="ghost"/>
  </joint>
</robot>
