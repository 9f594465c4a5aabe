<?xml version="1.0"?>
<!-- The founding study's robot: a 0.5 x 0.5 square footprint, height 1, centred on the base
     frame (RobotBody::square()). -->
<robot name="square">
  <link name="base_link">
    <collision>
      <geometry>
        <box size="0.5 0.5 1"/>
      </geometry>
    </collision>
  </link>
</robot>
