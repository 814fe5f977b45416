#!/usr/bin/env bash
# Installs missing dependencies, configures (once) and builds wmrnav in ./build (or $WMRNAV_BUILD_DIR).
# A second run only rebuilds what changed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WMRNAV_BUILD_DIR:-$root/build}
"$root/tools/install-deps.sh"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >&2
fi
jobs=${WMRNAV_JOBS:-$(nproc)}
cmake --build "$build" -j "$jobs" >&2
