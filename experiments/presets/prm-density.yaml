# Roadmap density for a URDF team: the sixteen discs and squares of
# examples/problems/warehouse-team-16.yaml (a mesh warehouse, swept motion checks) on PRMs of 100,
# 200 and 400 vertices per robot type and on lattices of spacing 1 and 0.5, with CBS and CBSw/P,
# the first 4, 8, 12, 16 robots until the first failure. The problem's robots, workspace and edge
# check stay; each representation replaces its roadmap and builds its conflict tables once, for
# all its instances. About 1.5 minutes on 2 cores.
name: prm-density
problems: [../../examples/problems/warehouse-team-16.yaml]
roadmaps:
  - {kind: prm, vertices: [100, 200, 400], k: 10, seed: 1}
  - {kind: lattice, resolution: [1, 2]}
solvers: [cbs, cbswp]
agents: {start: 4, step: 4, max: 16}
time_limit: 10
memory_limit_mb: 2048
