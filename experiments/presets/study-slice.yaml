# A slice of the founding study on the MovingAI benchmark: four of its maps (one per kind),
# r = 1 and 2, scenarios 1-5, CBS and CBSw/P, 4, 8, 12, ... agents until the first failure.
# The benchmark folder (with maps/ and scen-random/) is $MOVINGAI_DIR, else
# ../shared/benchmarks/movingai next to the repository; override it with
#   mrmp experiment experiments/presets/study-slice.yaml --set MOVINGAI_DIR=/abs/path/movingai
name: study-slice
maps:
  - "${MOVINGAI_DIR:-../../../shared/benchmarks/movingai}/maps/empty-16-16.map"
  - "${MOVINGAI_DIR:-../../../shared/benchmarks/movingai}/maps/random-32-32-10.map"
  - "${MOVINGAI_DIR:-../../../shared/benchmarks/movingai}/maps/room-32-32-4.map"
  - "${MOVINGAI_DIR:-../../../shared/benchmarks/movingai}/maps/maze-32-32-2.map"
scenarios:
  dir: "${MOVINGAI_DIR:-../../../shared/benchmarks/movingai}/scen-random"
  ids: [1, 2, 3, 4, 5]
resolutions: [1, 2]
solvers: [cbs, cbswp]
agents: {start: 4, step: 4}
time_limit: 60
memory_limit_mb: 4096
