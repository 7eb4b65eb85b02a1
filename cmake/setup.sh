#!/usr/bin/env bash
# The README's two commands:
#   bash cmake/setup.sh run    install missing Debian packages, build (Release),
#                              propagate the shipped default scenario
#   bash cmake/setup.sh test   install missing Debian packages, build, run all tests
set -euo pipefail
mode=${1:-run}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SWARMPROP_BUILD_DIR:-$root/build}

# python3-matplotlib: scripts/plot_technote_study.py (the technote study's plots).
packages=(build-essential cmake pkg-config libeigen3-dev libtbb-dev libxsimd-dev liberfa-dev
          libbenchmark-dev catch2 python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}"
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"

case "$mode" in
  run) cmake --build "$build" --target run_default ;;
  test) ctest --test-dir "$build" --output-on-failure -j"$(nproc)" ;;
  *) echo "usage: bash cmake/setup.sh run|test" >&2; exit 2 ;;
esac
