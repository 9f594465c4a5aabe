#!/usr/bin/env bash
# How a large plan animation performs in headless Chromium: a random 256x256 map (10% blocked)
# at r = 2 with 100 agents, solved by prioritized planning, rendered with `mrmp render`, then
# loaded and played by scripts/browser-check.py bench (load time to the first frame drawn, frame
# rate from requestAnimationFrame timing over the playback). Not part of ctest: it takes a
# minute or two. Prints the figures as JSON and fails when the page takes more than 3 s to load
# or drops below 20 frames per second in any one-second window.
#
# Usage: scripts/render-benchmark.sh [OUT_DIR]     (default: out/render-benchmark)
# Environment: MRMP_BIN (default: build/mrmp), SECONDS_PLAYED (default: 8).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mrmp="${MRMP_BIN:-$root/build/mrmp}"
out="${1:-$root/out/render-benchmark}"
mkdir -p "$out"

if [[ ! -x "$mrmp" ]]; then
  echo "render-benchmark: $mrmp not found; build first" >&2
  exit 2
fi
"$mrmp" generate map --kind random --width 256 --height 256 --obstacles 10 --seed 7 \
  --out "$out/random-256-256-10.map"
"$mrmp" generate scen --map "$out/random-256-256-10.map" --agents 100 --seed 7 \
  --out "$out/random-256-256-10.scen"
"$mrmp" solve -m "$out/random-256-256-10.map" -a "$out/random-256-256-10.scen" -k 100 -r 2 \
  -s pp -t 600 -o "$out/plan.json" --render "$out/plan.html"
ls -l "$out/plan.html"
python3 "$root/scripts/browser-check.py" bench "$out/plan.html" \
  --seconds "${SECONDS_PLAYED:-8}" --max-load-s 3 --min-fps 20
