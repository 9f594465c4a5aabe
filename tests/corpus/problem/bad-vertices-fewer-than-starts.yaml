name: corpus-prm
workspace:
  map: assets/room.map
robots:
  - {name: a, urdf: assets/disc.urdf, start: [0.5, 0.5], goal: [5.5, 5.5]}
  - {name: b, urdf: assets/disc.urdf, start: [5.5, 0.5], goal: [0.5, 5.5]}
rotation: false
roadmap:
  kind: prm
  vertices: 3
  k: 8
  seed: 1
