# Four robots of three kinds (two discs, a car, a wedge-shaped mesh robot) cross a warehouse
# with three shelves and two pillars, each kind on its own PRM over SE(2): the car and the
# wedge have to turn. Motions are checked as swept volumes.
name: warehouse-mixed-4
workspace:
  meshes:
    - {file: ../../envs/data/warehouse.obj}
  bounds: [0, 0, 10, 10]
robots:
  - {name: disc-a, urdf: ../../robots/models/disc.urdf, start: [1.0, 1.0, 0.0], goal: [9.0, 9.0, 0.0]}
  - {name: disc-b, urdf: ../../robots/models/disc.urdf, start: [9.0, 9.0, 0.0], goal: [1.0, 1.0, 0.0]}
  - {name: car, urdf: ../../robots/models/car.urdf, start: [2.5, 3.65, 0.0], goal: [7.5, 6.35, 3.14]}
  - {name: wedge, urdf: ../../robots/models/mesh_robot.urdf, start: [7.5, 3.65, 3.14], goal: [2.5, 6.35, 0.0]}
rotation: true
roadmap:
  kind: prm
  vertices: 120
  k: 8
  max_edge_length: 2.0
  seed: 7
  speed: 1.0
  angular_speed: 1.0
edge_check: swept
