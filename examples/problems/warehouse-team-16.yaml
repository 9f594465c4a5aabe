# Sixteen robots of two kinds (discs and squares, alternating) in the warehouse of warehouse.yaml,
# R(2), every start and goal at a point x.5, y.5 (a lattice point at spacing 1 and 0.5 from the
# origin). Placed by `mrmp generate problem --roadmap lattice --spacing 1 --seed 3`. Motions are
# checked as swept volumes. experiments/presets/prm-density.yaml sweeps its roadmap.
name: "warehouse-team-16"
workspace:
  meshes:
    - {file: "../../envs/data/warehouse.obj"}
  bounds: [0, 0, 10, 10]
robots:
  - {name: "disc-0", urdf: "../../robots/models/disc.urdf", start: [5.5, 9.5], goal: [1.5, 8.5]}
  - {name: "square-1", urdf: "../../robots/models/square.urdf", start: [9.5, 8.5], goal: [8.5, 7.5]}
  - {name: "disc-2", urdf: "../../robots/models/disc.urdf", start: [0.5, 0.5], goal: [8.5, 1.5]}
  - {name: "square-3", urdf: "../../robots/models/square.urdf", start: [7.5, 6.5], goal: [9.5, 6.5]}
  - {name: "disc-4", urdf: "../../robots/models/disc.urdf", start: [9.5, 3.5], goal: [8.5, 0.5]}
  - {name: "square-5", urdf: "../../robots/models/square.urdf", start: [7.5, 1.5], goal: [1.5, 7.5]}
  - {name: "disc-6", urdf: "../../robots/models/disc.urdf", start: [4.5, 1.5], goal: [7.5, 9.5]}
  - {name: "square-7", urdf: "../../robots/models/square.urdf", start: [1.5, 1.5], goal: [3.5, 3.5]}
  - {name: "disc-8", urdf: "../../robots/models/disc.urdf", start: [1.5, 9.5], goal: [8.5, 5.5]}
  - {name: "square-9", urdf: "../../robots/models/square.urdf", start: [9.5, 4.5], goal: [6.5, 0.5]}
  - {name: "disc-10", urdf: "../../robots/models/disc.urdf", start: [8.5, 1.5], goal: [9.5, 5.5]}
  - {name: "square-11", urdf: "../../robots/models/square.urdf", start: [0.5, 9.5], goal: [0.5, 0.5]}
  - {name: "disc-12", urdf: "../../robots/models/disc.urdf", start: [0.5, 8.5], goal: [9.5, 9.5]}
  - {name: "square-13", urdf: "../../robots/models/square.urdf", start: [8.5, 4.5], goal: [0.5, 7.5]}
  - {name: "disc-14", urdf: "../../robots/models/disc.urdf", start: [5.5, 1.5], goal: [7.5, 0.5]}
  - {name: "square-15", urdf: "../../robots/models/square.urdf", start: [1.5, 4.5], goal: [8.5, 8.5]}
rotation: false
roadmap:
  kind: lattice
  spacing: 1
  origin: [0.5, 0.5]
edge_check: swept
