#!/usr/bin/env bash
# The main job on the default scene (maps/default.yaml): writes out/demo.png and out/demo.json.
# Installs missing packages, configures and builds first.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WMRNAV_BUILD_DIR:-$root/build}
"$root/tools/build.sh"
out=${WMRNAV_OUT_DIR:-$root/out}
mkdir -p "$out"
"$build/wmrnav" track "${1:-$root/maps/default.yaml}" --controller fuzzy --png "$out/demo.png" --json "$out/demo.json"
