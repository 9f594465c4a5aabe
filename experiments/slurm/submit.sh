#!/usr/bin/env bash
# Submits a sweep as a Slurm job array, one shard per array task (sweep-array.sbatch).
#
# Usage: experiments/slurm/submit.sh [OPTION]... SWEEP.yaml OUT_DIR [-- SBATCH_OPTION...]
#   --shards N         split the series into N shards, array indices 1..N (default 1)
#   --only LIST        submit only these array indices, e.g. 3 or 2,5-7 (default 1-N)
#   --jobs J           instances at once per task (default: the task's CPUs, --cpus-per-task)
#   --set NAME=VALUE   passed to `mrmp experiment` (repeatable)
# SBATCH_OPTIONs after `--` go to sbatch (--cpus-per-task, --time, --partition, --mem...).
# Environment: MRMP_BIN (default: build/mrmp of this checkout).
#
# Checks the sweep file with `mrmp experiment --dry-run` first, so bad input fails here and not
# in N queued jobs. Logs go to OUT_DIR/logs/shard-I.out (appended to by requeued and resubmitted
# runs). Prints the array job id on stdout. Submitting again with the same SWEEP, OUT_DIR and
# N (all indices or --only) resumes those shards.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
mrmp="${MRMP_BIN:-$root/build/mrmp}"

usage() {
  sed -n '4,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
die() {
  echo "submit: $*" >&2
  exit 2
}

shards=1
only=""
experiment_args=()
positional=()
while (($# > 0)); do
  case "$1" in
    --shards) (($# >= 2)) || usage; shards="$2"; shift 2 ;;
    --only) (($# >= 2)) || usage; only="$2"; shift 2 ;;
    --jobs) (($# >= 2)) || usage; experiment_args+=(--jobs "$2"); shift 2 ;;
    --set) (($# >= 2)) || usage; experiment_args+=(--set "$2"); shift 2 ;;
    -h | --help) usage ;;
    --) shift; break ;;
    -*) die "unknown option '$1' (sbatch options go after --)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
((${#positional[@]} == 2)) || usage
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "--shards must be a positive integer, got '$shards'"
[[ -z "$only" || "$only" =~ ^[0-9,-]+$ ]] || die "--only expects indices like 3 or 2,5-7"
command -v sbatch > /dev/null || die "sbatch not found (is this a Slurm login node?)"
[[ -x "$mrmp" ]] || die "$mrmp not found; build first or set MRMP_BIN"

sweep="$(realpath "${positional[0]}")"
mkdir -p "${positional[1]}/logs"
out="$(realpath "${positional[1]}")"

"$mrmp" experiment "$sweep" --dry-run --shard "1/$shards" "${experiment_args[@]}" >&2

sbatch --parsable --array="${only:-1-$shards}" --output="$out/logs/shard-%a.out" \
  --export="ALL,MRMP_BIN=$(realpath "$mrmp")" "$@" \
  "$here/sweep-array.sbatch" "$sweep" "$out" "$shards" "${experiment_args[@]}"
echo "submit: when every task is done: $mrmp merge $out/results.csv $out/shard-*/results.csv" >&2
