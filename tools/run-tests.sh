#!/usr/bin/env bash
# The whole test suite: installs missing packages, configures and builds, then runs every test
# (C++ unit and integration tests through ctest, including the full MovingAI conformance check
# and the install + consumer-project test), then the sanitizer stages (tools/sanitize.sh: ASan +
# UBSan, then --tsan; WMRNAV_SANITIZERS=0 skips both). Shared maps are read from ../shared/maps or
# $WMRNAV_DATA_DIR; tests that need them skip with a message when they are absent.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WMRNAV_BUILD_DIR:-$root/build}
"$root/tools/build.sh"
jobs=${WMRNAV_JOBS:-$(nproc)}
ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"
# Sanitizer stage (default; WMRNAV_SANITIZERS=0 skips it): clang-14 ASan + UBSan build of the
# library, unit tests and fuzz targets in build-asan; unit tests and fuzz smoke runs under them,
# leaks counted. Then ThreadSanitizer (build-tsan): the library modules below the pipeline and
# the tests that run wmrnav code on several threads (~5 min cold on 2 cores). docs/hardening.md
# has the measured cost of both.
if [[ "${WMRNAV_SANITIZERS:-1}" != 0 ]]; then
  "$root/tools/sanitize.sh"
  "$root/tools/sanitize.sh" --tsan
fi
