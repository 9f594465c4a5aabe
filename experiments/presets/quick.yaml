# The quick preset: the study's protocol on maps the project generates itself, one of each kind
# the study uses (empty, random, room, maze), small enough to finish in a few minutes on 2 cores.
# scripts/run-demo.sh generates the maps and scenarios into out/demo/data and runs it; with
# another data folder, pass --set MRMP_DEMO_DATA=/absolute/path.
name: quick
maps: ["${MRMP_DEMO_DATA:-../../out/demo/data}"]
scenarios:
  dir: "${MRMP_DEMO_DATA:-../../out/demo/data}"
  ids: [1, 2, 3]
resolutions: [1, 2]
solvers: [cbs, cbswp]
agents: {start: 4, step: 4}
time_limit: 5
memory_limit_mb: 2048
seeds: [1]
edge_check: midpoint
footprint: 0.5
