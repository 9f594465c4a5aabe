#!/usr/bin/env bash
# One shard of an mrmp sweep per Slurm array task (experiments/README.md, "Slurm job arrays").
#
#   sbatch --array=1-N [SBATCH_OPTION]... experiments/slurm/sweep-array.sbatch \
#     SWEEP.yaml OUT_DIR N [EXPERIMENT_OPTION]...
#
# Array task I runs `mrmp experiment SWEEP.yaml --shard I/N --out OUT_DIR/shard-I`. Shards are
# 1-based, so the array indices are 1..N. N is an argument rather than SLURM_ARRAY_TASK_COUNT so
# that resubmitting some indices (`--array=3,7`) runs the same shards of the same split.
# Resumable: a requeued or resubmitted task reruns the same command, which skips the instances
# already in OUT_DIR/shard-I/results.csv and continues each series where it stopped. On
# scancel, requeue or the time limit Slurm sends SIGTERM: mrmp kills its running instances
# (left unrecorded, so the next run runs them) and exits 1.
#
# EXPERIMENT_OPTIONs go to `mrmp experiment` (e.g. --set MOVINGAI_DIR=/abs/path); without
# --jobs, it runs SLURM_CPUS_PER_TASK instances at once (1 when unset). MRMP_BIN selects the
# binary (default: build/mrmp under the submit folder). Relative paths resolve against the
# submit folder. experiments/slurm/submit.sh checks the sweep first and fills all this in.
#SBATCH --job-name=mrmp-sweep
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

die() {
  echo "sweep-array: $*" >&2
  exit 2
}

(($# >= 3)) || die "usage: sbatch --array=1-N sweep-array.sbatch SWEEP.yaml OUT_DIR N [OPTION]..."
sweep="$1"
out="$2"
shards="$3"
shift 3
[[ -n "${SLURM_ARRAY_TASK_ID:-}" ]] || die "not an array task (submit with sbatch --array=1-$shards)"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "shard count must be a positive integer, got '$shards'"
index="$SLURM_ARRAY_TASK_ID"
((index >= 1 && index <= shards)) || die "array index $index outside 1-$shards (shards are 1-based)"

mrmp="${MRMP_BIN:-${SLURM_SUBMIT_DIR:-.}/build/mrmp}"
[[ -x "$mrmp" ]] || die "$mrmp not found or not executable (set MRMP_BIN)"

jobs=(--jobs "${SLURM_CPUS_PER_TASK:-1}")
for arg in "$@"; do
  case "$arg" in -j | --jobs | -j* | --jobs=*) jobs=() ;; esac
done

echo "sweep-array: job ${SLURM_JOB_ID:-?} (array ${SLURM_ARRAY_JOB_ID:-?}_$index)," \
  "restart ${SLURM_RESTART_COUNT:-0}, host $(hostname), $(date -u +%Y-%m-%dT%H:%M:%SZ)"
exec "$mrmp" experiment "$sweep" --shard "$index/$shards" --out "$out/shard-$index" \
  "${jobs[@]}" "$@"
