<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <geometry>
        <mesh filename="meshes/tetra.obj" scale="1 1 1"/>
      </geometry>
    </collision>
  </link>
</robot>
