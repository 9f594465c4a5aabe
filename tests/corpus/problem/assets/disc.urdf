<?xml version="1.0"?>
<!-- A disc robot: a z-axis cylinder of radius 0.25 and height 0.2 centred on the base frame. -->
<robot name="disc">
  <link name="base_link">
    <collision>
      <geometry>
        <cylinder radius="0.25" length="0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
