#!/usr/bin/env bash
# Long fuzzing runs of the loaders (docs/hardening.md). Builds the libFuzzer targets in the
# sanitizer build (tools/sanitize.sh's build-asan, ASan + UBSan) if needed, then runs each for
# SECONDS, growing build-asan/fuzz-corpus/<target> (kept between runs) from the checked-in seeds
# and the real files; crashes go to build-asan/fuzz-crashes/<target>/. Prints executions and the
# time spent per target, and appends them to build-asan/fuzz-corpus/times.tsv (one line per run:
# UTC end, target, wall seconds, executions, exit code, CPU seconds).
# usage: tools/fuzz.sh [SECONDS] [TARGET...]   (targets: tests/fuzz/fuzz_<TARGET>.cpp)
# WMRNAV_FUZZ_TIMEOUT: seconds (wall) after which an input counts as a hang (default 10; raise it
# for niced runs on a loaded machine, where a 1 s input can take 10 s of wall time).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WMRNAV_ASAN_BUILD_DIR:-$root/build-asan}
secs=${1:-600}
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then
  for f in "$root"/tests/fuzz/fuzz_*.cpp; do
    n=$(basename "${f%.cpp}")
    targets+=("${n#fuzz_}")
  done
fi
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "fuzz: configuring the sanitizer build first (tools/sanitize.sh)" >&2
  WMRNAV_SKIP_TESTS=1 "$root/tools/sanitize.sh" || true
fi
exes=()
for t in "${targets[@]}"; do exes+=("fuzz_$t"); done
# Serialised: several fuzz.sh runs may share build-asan (two targets fuzzed at once).
# WMRNAV_FUZZ_BUILD=0 runs the binaries as they are (a campaign while a build runs elsewhere).
if [[ "${WMRNAV_FUZZ_BUILD:-1}" != 0 ]]; then
  flock "$build/.fuzz-build.lock" cmake --build "$build" -j "${WMRNAV_JOBS:-$(nproc)}" \
    --target "${exes[@]}" >&2
fi
data=${WMRNAV_DATA_DIR:-$root/../shared/maps}
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp:print_suppressions=0"
export PATH=/usr/lib/llvm-14/bin:$PATH  # llvm-symbolizer: readable reports, function-name suppressions
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Real files per target, read in place (as in tests/fuzz/CMakeLists.txt).
declare -A real=(
  [movingai_map]="$data/movingai $data/movingai_street" [movingai_scen]="$data/movingai $data/movingai_street"
  [ros_yaml]="$data/ros" [pgm]="$data/ros $data/image" [png]="$data/image $data/ros"
  [svg_map]="$data/polygon" [svg_footprint]="$data/polygon" [scene_yaml]="$root/maps $root/config/tuning/scenes"
  [fll]="$root/config/fuzzy" [gains]="$root/config/gains" [tuning]="$root/config/tuning"
  [bench]="$root/benchmarks/configs")
status=0
for t in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$t" crashes="$build/fuzz-crashes/$t"
  mkdir -p "$corpus" "$crashes"
  dirs=("$root/tests/fuzz/corpus/$t")
  for d in ${real[$t]:-}; do [[ -d "$d" ]] && dirs+=("$d"); done
  start=$(date +%s)
  set +e
  # /usr/bin/time: the CPU seconds the fuzzer got (at nice 19 on a loaded machine far below
  # the wall seconds; both are logged).
  /usr/bin/time -f '%U %S' -o "$build/fuzz-corpus/$t.cpu" \
    "$build/tests/fuzz/fuzz_$t" -max_total_time="$secs" -timeout="${WMRNAV_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2560 \
    -max_len=65536 -dict="$root/tests/fuzz/dict/$t.dict" -artifact_prefix="$crashes/" \
    -print_final_stats=1 "$corpus" "${dirs[@]}" 2>"$build/fuzz-corpus/$t.log"
  rc=$?
  set -e
  end=$(date +%s)
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/fuzz-corpus/$t.log" | grep -o '[0-9]*$' || echo "?")
  cpu=$(awk 'END { printf "%.0f", $1 + $2 }' "$build/fuzz-corpus/$t.cpu" 2>/dev/null || echo "?")
  printf '%s\t%s\t%s s\t%s execs\trc %s\t%s s cpu\n' "$(date -u +%FT%TZ)" "$t" "$((end - start))" \
    "$execs" "$rc" "$cpu" |
    tee -a "$build/fuzz-corpus/times.tsv"
  ((rc == 0)) || status=1
done
exit $status
