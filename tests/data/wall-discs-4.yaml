# Four disc robots around the wall of wall.obj in a 4 x 4 room, R(2), starts and goals on whole
# coordinates (lattice points at every resolution); the sweep tests replace its roadmap.
name: wall-discs-4
workspace:
  meshes:
    - {file: wall.obj}
  bounds: [0, 0, 4, 4]
robots:
  - {name: d0, urdf: ../../robots/models/disc.urdf, start: [1, 1], goal: [3, 3]}
  - {name: d1, urdf: ../../robots/models/disc.urdf, start: [3, 3], goal: [1, 1]}
  - {name: d2, urdf: ../../robots/models/disc.urdf, start: [1, 3], goal: [2, 1]}
  - {name: d3, urdf: ../../robots/models/disc.urdf, start: [2, 1], goal: [1, 3]}
rotation: false
roadmap:
  kind: prm
  vertices: 40
  k: 8
  seed: 3
edge_check: swept
