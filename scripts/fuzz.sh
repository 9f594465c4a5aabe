#!/usr/bin/env bash
# Builds the libFuzzer targets (build-fuzz: clang, -DMRMP_FUZZ=ON) and runs each for SECONDS
# (default 60), seeded from tests/corpus/<format>/ and its fuzz/<target>.dict, then prints what
# each tried and found. A finding is a crash, a sanitizer report, an exception other than
# InputError/ParseError, a broken invariant, an input running over 10 s or over 2 GB of memory;
# its input is saved as out/fuzz/<target>/{crash,timeout,oom,leak}-<sha1> (reproduce:
# build-fuzz/fuzz/<target>_fuzzer FILE; those of earlier runs move to earlier/). New inputs found
# are kept in out/fuzz/<target>/corpus/, so a second run continues from them. Exit code 1 when
# anything was found.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      targets: map scen problem urdf plan csv
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then targets=(map scen problem urdf plan csv); fi
build=${MRMP_FUZZ_BUILD_DIR:-$root/build-fuzz}
out=${MRMP_FUZZ_OUT_DIR:-$root/out/fuzz}
lock=${MRMP_BUILD_LOCK:-/tmp/mrmp-build.lock}

# The corpus folder of each target.
declare -A seeds=([map]=map [scen]=scen [problem]=problem [urdf]=urdf [plan]=plan [csv]=results)
fuzzers=()
for t in "${targets[@]}"; do
  [[ -n ${seeds[$t]:-} ]] || { echo "fuzz: unknown target '$t' (map scen problem urdf plan csv)" >&2; exit 2; }
  fuzzers+=("${t}_fuzzer")
done

if [[ ! -f $build/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMRMP_FUZZ=ON -DMRMP_BUILD_TESTS=OFF -DMRMP_BUILD_BENCHMARKS=OFF -DMRMP_BUILD_EXAMPLES=OFF >/dev/null
fi
# The build shares a lock with other builds of this tree (2 cores).
flock "$lock" cmake --build "$build" -j2 --target "${fuzzers[@]}"

# Each input is written to a file for the loaders: milliseconds on a disk (ext4 flushes a file
# truncated and rewritten), microseconds on tmpfs.
if [[ -z ${TMPDIR:-} && -d /dev/shm && -w /dev/shm ]]; then export TMPDIR=/dev/shm; fi

found=0
printf '\n%-8s %10s %8s %8s  %s\n' target inputs exec/s findings notes
for t in "${targets[@]}"; do
  dir=$out/$t
  mkdir -p "$dir/corpus" "$dir/earlier"
  # Findings of earlier runs move aside, so the count below is this run's.
  find "$dir" -maxdepth 1 -type f -regex '.*/\(crash\|timeout\|oom\|leak\)-.*' \
    -exec mv -f {} "$dir/earlier/" \;
  log=$dir/log.txt
  rc=0
  "$build/fuzz/${t}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -dict="$root/fuzz/${t}_fuzzer.dict" -artifact_prefix="$dir/" \
    "$dir/corpus" "$root/tests/corpus/${seeds[$t]}" >"$log" 2>&1 || rc=$?
  inputs=$(awk '/stat::number_of_executed_units/ {n = $2} END {print n}' "$log")
  if [[ -z $inputs ]]; then  # no final stats after a crash: the last "#N" status line
    inputs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#')
  fi
  speed=$(awk '/stat::average_exec_per_sec/ {n = $2} END {print n}' "$log")
  findings=$(find "$dir" -maxdepth 1 -type f -regex '.*/\(crash\|timeout\|oom\|leak\)-.*' | wc -l)
  note=""
  if ((rc != 0 || findings > 0)); then
    found=1
    note=$(grep -m1 -E '==fuzz finding==|ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|LeakSanitizer|libFuzzer)|runtime error:' "$log" || true)
    note="${note:0:110} (see $log)"
  fi
  printf '%-8s %10s %8s %8s  %s\n' "$t" "${inputs:-?}" "${speed:-?}" "$findings" "$note"
done
exit "$found"
