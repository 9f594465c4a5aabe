# Four disc robots swap corners of an open 6 x 6 room on a 0.5-spaced lattice (R(2)).
name: open-lattice-4
workspace:
  bounds: [0, 0, 6, 6]
robots:
  - {name: d0, urdf: ../../robots/models/disc.urdf, start: [0.5, 0.5], goal: [5.5, 5.5]}
  - {name: d1, urdf: ../../robots/models/disc.urdf, start: [5.5, 5.5], goal: [0.5, 0.5]}
  - {name: d2, urdf: ../../robots/models/disc.urdf, start: [0.5, 5.5], goal: [5.5, 0.5]}
  - {name: d3, urdf: ../../robots/models/disc.urdf, start: [5.5, 0.5], goal: [0.5, 5.5]}
rotation: false
roadmap:
  kind: lattice
  spacing: 0.5
  origin: [0.5, 0.5]
edge_check: midpoint
