# Six robots of three kinds (two discs, two cars, two squares) cross the warehouse of
# warehouse.yaml in opposite pairs, one PRM per robot kind over SE(2) (the cars have to turn).
# Motions are checked as swept volumes. Harder for CBS than warehouse.yaml: the pairs meet head on.
name: warehouse-mixed-6
workspace:
  meshes:
    - {file: ../../envs/data/warehouse.obj}
  bounds: [0, 0, 10, 10]
robots:
  - {name: disc-a, urdf: ../../robots/models/disc.urdf, start: [1.0, 1.0, 0.0], goal: [9.0, 9.0, 0.0]}
  - {name: disc-b, urdf: ../../robots/models/disc.urdf, start: [9.0, 9.0, 0.0], goal: [1.0, 1.0, 0.0]}
  - {name: car-a, urdf: ../../robots/models/car.urdf, start: [2.5, 3.65, 0.0], goal: [7.5, 6.35, 3.14]}
  - {name: car-b, urdf: ../../robots/models/car.urdf, start: [7.5, 6.35, 3.14], goal: [2.5, 3.65, 0.0]}
  - {name: square-a, urdf: ../../robots/models/square.urdf, start: [5.0, 1.0, 0.0], goal: [5.0, 9.0, 0.0]}
  - {name: square-b, urdf: ../../robots/models/square.urdf, start: [5.0, 9.0, 0.0], goal: [5.0, 1.0, 0.0]}
rotation: true
roadmap:
  kind: prm
  vertices: 100
  k: 10
  max_edge_length: 2.0
  seed: 7
  speed: 0.5
  angular_speed: 0.8
edge_check: swept
