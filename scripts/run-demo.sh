#!/usr/bin/env bash
# The quick experiment end to end: generates the quick preset's maps and scenarios, runs
# experiments/presets/quick.yaml (the study's protocol, every instance in its own process) and
# writes the report (Table II summary, figures, index).
#
# Usage: scripts/run-demo.sh [OUT_DIR]      (default: out/demo)
# Environment: MRMP_BIN (default: build/mrmp), JOBS (default: number of cores).
# Rerunning resumes: instances already in OUT_DIR/results.csv are skipped.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mrmp="${MRMP_BIN:-$root/build/mrmp}"
out="${1:-$root/out/demo}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
data="$out/data"

if [[ ! -x "$mrmp" ]]; then
  echo "run-demo: $mrmp not found; build first: cmake -S . -B build && cmake --build build -j" >&2
  exit 2
fi

mkdir -p "$data"
# One 16x16 map of each kind the study uses, named like the MovingAI maps.
"$mrmp" generate map --kind empty --width 16 --height 16 --out "$data/empty-16-16.map"
"$mrmp" generate map --kind random --width 16 --height 16 --obstacles 10 --seed 1 \
  --out "$data/random-16-16-10.map"
"$mrmp" generate map --kind room --width 16 --height 16 --room-size 3 --seed 1 \
  --out "$data/room-16-16-3.map"
"$mrmp" generate map --kind maze --width 16 --height 16 --corridor-width 2 --seed 1 \
  --out "$data/maze-16-16-2.map"
for map in "$data"/*.map; do
  for id in 1 2 3; do
    "$mrmp" generate scen --map "$map" --agents 64 --seed "$id" \
      --out "${map%.map}-random-$id.scen" > /dev/null
  done
done

jobs=()
if [[ -n "${JOBS:-}" ]]; then jobs=(--jobs "$JOBS"); fi
"$mrmp" experiment "$root/experiments/presets/quick.yaml" --out "$out" \
  --set MRMP_DEMO_DATA="$data" "${jobs[@]}"
"$mrmp" report "$out/results.csv" --out "$out/report"

echo
echo "results: $out/results.csv"
echo "report:  $out/report/index.html (Markdown: $out/report/index.md, table: $out/report/summary.md)"
