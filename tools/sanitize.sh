#!/usr/bin/env bash
# Sanitizer stage of the test suite (called by tools/run-tests.sh): an ASan + UBSan build with
# clang-14 (-fsanitize=address,undefined,float-cast-overflow; GCC's "undefined" leaves the last
# one out) of only what the tests need — the library modules, the unit-test binaries and the
# libFuzzer targets — in its own folder (build-asan, ccache on), then the unit tests and a
# fixed-time fuzz run of every loader under the sanitizers, leaks counted
# (LSan suppressions for third-party libraries only: tools/lsan.supp).
#   WMRNAV_ASAN_BUILD_DIR  build folder (default <repo>/build-asan)
#   WMRNAV_FUZZ_SECONDS    seconds per fuzz smoke run (default 4)
#   WMRNAV_SANITIZE_EXCLUDE  ctest -E regex of unit tests left to the main build (default below)
#   --tsan                 instead: ThreadSanitizer build (build-tsan, WMRNAV_TSAN_BUILD_DIR) of the
#                          tests that run wmrnav code on several threads, and those tests
#                          (WMRNAV_TSAN_TESTS: ctest -R regex); suppressions: tools/tsan.supp
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=asan
[[ "${1:-}" == "--tsan" ]] && mode=tsan
"$root/tools/install-deps.sh"
jobs=${WMRNAV_JOBS:-$(nproc)}
t0=$(date +%s)
if [[ $mode == asan ]]; then
  build=${WMRNAV_ASAN_BUILD_DIR:-$root/build-asan}
  flags="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow"
  flags+=" -fno-sanitize-recover=all -fsanitize=fuzzer-no-link"
  fuzz=ON
else
  build=${WMRNAV_TSAN_BUILD_DIR:-$root/build-tsan}
  flags="-O1 -g1 -fno-omit-frame-pointer -fsanitize=thread"
  fuzz=OFF
fi
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="${flags/-fsanitize=fuzzer-no-link/}" \
    -DCMAKE_SHARED_LINKER_FLAGS="${flags/-fsanitize=fuzzer-no-link/}" \
    -DWMRNAV_BUILD_CLI=OFF -DWMRNAV_BUILD_BENCHMARKS=OFF -DWMRNAV_BUILD_PYTHON=OFF -DWMRNAV_FUZZ=$fuzz >&2
fi
if [[ $mode == asan ]]; then
  units=(core scene collision grid planning geometry metrics smoothing robot control tuning render
         ompl hardening)
  targets=()
  for u in "${units[@]}"; do targets+=("test_$u"); done
  targets+=(test_bench_config test_concurrency)
  for f in "$root"/tests/fuzz/fuzz_*.cpp; do targets+=("$(basename "${f%.cpp}")"); done
else
  # Every test that runs wmrnav code on several threads (docs/hardening.md, ThreadSanitizer).
  targets=(test_concurrency test_tuning test_collision test_control)
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]}" >&2
[[ "${WMRNAV_SKIP_TESTS:-0}" == 1 ]] && exit 0
t1=$(date +%s)
echo "sanitize: $mode build of ${#targets[@]} targets in $((t1 - t0)) s" >&2

export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tools/tsan.supp"
# Symbolized stacks: readable reports, and LSan suppressions match function names, not only
# library names (tools/lsan.supp). llvm-14's llvm-symbolizer is found on PATH.
export PATH=/usr/lib/llvm-14/bin:$PATH
export WMRNAV_FUZZ_SECONDS=${WMRNAV_FUZZ_SECONDS:-4}
if [[ $mode == asan ]]; then
  # Unit tests of the built binaries only (NOT_BUILT: the CLI, plugin and install tests run in
  # the main build), then the fuzz smoke runs. Left to the main build: the map-scale sweeps
  # (every Bench-MR/ROS query, 10,000-pose soundness per map, reference collision sweeps of the
  # shared maps), 10-60x slower under ASan and exercising the code the unit tests cover
  # (docs/hardening.md lists them); WMRNAV_SANITIZE_EXCLUDE replaces the list.
  heavy='AStarDefaultsMaps|HeadingCSpaceMaps|SmoothingMaps|CollisionFiles|CollisionReference'
  heavy+='|SmootherWarehouse|AStarHeading.SolvesTheParkingQueries|FuzzyTracksParking1Query0WithCar'
  heavy+='|HundredRunsOnEnv1|NeverMissesWhatDenseSamplingFinds'
  ctest --test-dir "$build" --output-on-failure -j "$jobs" -L 'unit|fuzz' \
    -E "NOT_BUILT|${WMRNAV_SANITIZE_EXCLUDE:-$heavy}" --timeout 900
else
  # The tests that start threads (TSan reports races between threads only; the others would
  # only cost time).
  threaded='Concurrency\.|ThreadPool\.|BinaryGA\.SameSeedSameRunAcrossThreadCounts|BinaryGA\.ObjectiveErrorsPropagate'
  threaded+='|FuzzyTuner\.ShortRunIsReproducibleAcrossThreads|CollisionWorld\.ThreadsGiveIdenticalResults'
  threaded+='|Simulator\.ParallelRunsMatchSequentialOnes'
  ctest --test-dir "$build" --output-on-failure -j "$jobs" -R "${WMRNAV_TSAN_TESTS:-$threaded}" \
    -E 'NOT_BUILT' --timeout 900
fi
t2=$(date +%s)
echo "sanitize: $mode tests in $((t2 - t1)) s, stage total $((t2 - t0)) s" >&2
