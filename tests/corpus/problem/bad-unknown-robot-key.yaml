name: corpus-lattice
workspace:
  bounds: [0, 0, 4, 4]
robots:
  - {name: a, speed: 2, urdf: assets/disc.urdf, start: [0.5, 0.5], goal: [3.5, 3.5]}
  - {name: b, urdf: assets/disc.urdf, start: [3.5, 3.5], goal: [0.5, 0.5]}
rotation: false
roadmap:
  kind: lattice
  spacing: 1
  origin: [0.5, 0.5]
