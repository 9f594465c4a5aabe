# The full founding study (Lee, Motes, Morales, Amato): the 27 MovingAI maps at r = 1, 2, 4,
# the 25 random scenarios, CBS and CBSw/P, 4, 8, 12, ... agents until the first failure within
# 900 s. About 1300 CPU-hours (see experiments/README.md): shard it over a cluster.
# The benchmark folder is $MOVINGAI_DIR, else ../shared/benchmarks/movingai next to the
# repository, or --set MOVINGAI_DIR=/abs/path/movingai.
name: full-study
maps: ["${MOVINGAI_DIR:-../../../shared/benchmarks/movingai}/maps"]
scenarios:
  dir: "${MOVINGAI_DIR:-../../../shared/benchmarks/movingai}/scen-random"
  ids: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]
resolutions: [1, 2, 4]
solvers: [cbs, cbswp]
agents: {start: 4, step: 4}
time_limit: 900
memory_limit_mb: 16384
seeds: [1]
edge_check: midpoint
footprint: 0.5
