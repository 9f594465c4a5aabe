<?xml version="1.0"?>
<!-- A car-like robot: a 0.8 x 0.4 x 0.3 body centred on the base frame and a 0.3 x 0.3 x 0.2
     cabin on a fixed joint. The cabin's pose composes the joint origin (x -0.1, z 0.15) with
     its collision origin (z 0.1): its centre is at (-0.1, 0, 0.25) in the base frame, so it
     sits on top of the body, towards the rear. -->
<robot name="car">
  <link name="base_link">
    <collision>
      <geometry>
        <box size="0.8 0.4 0.3"/>
      </geometry>
    </collision>
  </link>
  <link name="cabin">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry>
        <box size="0.3 0.3 0.2"/>
      </geometry>
    </collision>
  </link>
  <joint name="cabin_joint" type="fixed">
    <parent link="base_link"/>
    <child link="cabin"/>
    <origin xyz="-0.1 0 0.15" rpy="0 0 0"/>
  </joint>
</robot>
