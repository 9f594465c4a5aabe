<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
    <collision>
      <geometry>
        <mesh filename="meshes/nan-vertex.obj"/>
      </geometry>
    </collision>
  </link>
</robot>
