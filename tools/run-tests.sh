#!/usr/bin/env bash
# The whole test suite: installs missing packages, configures and builds, then runs every test
# (C++ unit and integration tests through ctest, including the full MovingAI conformance check
# and the install + consumer-project test); WMRNAV_SANITIZERS=1 adds the sanitizer stage
# (tools/sanitize.sh). Shared maps are read from ../shared/maps or
# $WMRNAV_DATA_DIR; tests that need them skip with a message when they are absent.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WMRNAV_BUILD_DIR:-$root/build}
"$root/tools/build.sh"
jobs=${WMRNAV_JOBS:-$(nproc)}
ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"
# Sanitizer stage: ASan + UBSan build of the library, unit tests and fuzz targets; unit tests and
# fuzz smoke runs under them (docs/hardening.md). Opt-in (WMRNAV_SANITIZERS=1) until a cold run
# of it has been timed within CI's budget and seen green end to end; then it becomes the default.
if [[ "${WMRNAV_SANITIZERS:-0}" == 1 ]]; then
  "$root/tools/sanitize.sh"
fi
