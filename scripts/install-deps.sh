#!/usr/bin/env bash
# Installs the Debian 12 packages mrmp builds against; skips what is already installed.
set -euo pipefail

packages=(
  build-essential cmake clang-format
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libfcl-dev libccd-dev libeigen3-dev libassimp-dev liburdfdom-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libboost-graph-dev
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev
  python3-matplotlib librsvg2-bin ompl-demos chromium
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
