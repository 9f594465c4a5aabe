<?xml version="1.0"?>
<!-- A wedge-shaped robot described by a mesh: a triangular prism of footprint 0.6 x 0.4
     pointing along +x, z in [-0.1, 0.1] (meshes/wedge.stl, 8 triangles). -->
<robot name="mesh_robot">
  <link name="base_link">
    <collision>
      <geometry>
        <mesh filename="meshes/wedge.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
