name: corpus-lattice
workspace:
  bounds: [0, 0, 4, 4]
robots: abc
rotation: false
roadmap:
  kind: lattice
  spacing: 1
  origin: [0.5, 0.5]
