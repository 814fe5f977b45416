#!/usr/bin/env bash
# A long fuzz campaign on a shared machine (docs/hardening.md): slices of tools/fuzz.sh (SLICE s,
# default 600) at nice 19 until END (UTC, any `date -d` time: 18:30, 'tomorrow 06:00'; default
# 18:30), always the target with the least time
# in times.tsv first; a second process only while the 1-min load average is < 2 (LANES=N instead
# keeps N processes running whatever the load: nice 19 only takes idle CPU). A target that
# exits non-zero twice leaves the rotation (its inputs stay in build-asan/fuzz-crashes/<target>).
# Builds the fuzz targets first, then runs the binaries as they are (edits do not disturb it).
# usage: nohup setsid nice -n 19 tools/fuzz-campaign.sh [END] > fuzz-campaign.log 2>&1 &
#   TARGETS="png bench" restricts the rotation; WMRNAV_ASAN_BUILD_DIR as in tools/fuzz.sh.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WMRNAV_ASAN_BUILD_DIR:-$root/build-asan}
end=$(date -u -d "${1:-18:30}" +%s)
slice=${SLICE:-600}
export WMRNAV_DATA_DIR=${WMRNAV_DATA_DIR:-$root/../shared/maps} WMRNAV_JOBS=1 WMRNAV_FUZZ_TIMEOUT=${WMRNAV_FUZZ_TIMEOUT:-30}
read -ra targets <<<"${TARGETS:-movingai_map movingai_scen ros_yaml pgm png svg_map svg_footprint scene_yaml fll gains tuning bench}"
declare -A spent=() fails=() pid_of=()
tsv=$build/fuzz-corpus/times.tsv
for t in "${targets[@]}"; do  # a restarted campaign goes on from the logged wall seconds
  spent[$t]=$(awk -F'\t' -v t="$t" '$2 == t { s += $3 } END { print s + 0 }' "$tsv" 2>/dev/null || echo 0)
  fails[$t]=0
done
log() { echo "$(date -u +%FT%TZ) $*"; }
pick() {  # the target with the least campaign time, not running, not dropped
  local best="" t
  for t in "${targets[@]}"; do
    [[ -n "${pid_of[$t]:-}" ]] && continue
    ((fails[$t] >= 2)) && continue
    [[ -x "$build/tests/fuzz/fuzz_$t" ]] || continue  # not built
    if [[ -z "$best" ]] || ((spent[$t] < spent[$best])); then best=$t; fi
  done
  echo "$best"
}
reap() {
  local t rc
  for t in "${!pid_of[@]}"; do
    if ! kill -0 "${pid_of[$t]}" 2>/dev/null; then
      wait "${pid_of[$t]}"; rc=$?
      ((rc == 0)) || { fails[$t]=$((fails[$t] + 1)); log "$t exited $rc (failure ${fails[$t]})"; }
      unset "pid_of[$t]"
    fi
  done
}
start() {
  local t=$1 secs=$2
  spent[$t]=$((spent[$t] + secs))
  log "start $t for $secs s (lane $((${#pid_of[@]} + 1)), load $(cut -d' ' -f1 /proc/loadavg))"
  nice -n 19 "$root/tools/fuzz.sh" "$secs" "$t" >/dev/null 2>&1 &
  pid_of[$t]=$!
}
[[ -f "$build/CMakeCache.txt" ]] || WMRNAV_SKIP_TESTS=1 WMRNAV_ASAN_BUILD_DIR=$build "$root/tools/sanitize.sh"
exes=()
for t in "${targets[@]}"; do exes+=("fuzz_$t"); done
flock "$build/.fuzz-build.lock" cmake --build "$build" -j "$(nproc)" --target "${exes[@]}" >&2 || exit 1
export WMRNAV_FUZZ_BUILD=0
log "campaign until $(date -u -d @"$end" +%T) UTC, slices of $slice s"
while :; do
  reap
  now=$(date +%s)
  left=$((end - now))
  ((left < 60)) && break
  secs=$((left < slice ? left : slice))
  n=${#pid_of[@]}
  load=$(cut -d' ' -f1 /proc/loadavg)
  want=0
  if [[ -n "${LANES:-}" ]]; then
    ((n < LANES)) && want=1
  elif ((n == 0)) || { ((n == 1)) && awk -v l="$load" 'BEGIN { exit !(l < 2) }'; }; then
    want=1
  fi
  if ((want)); then
    t=$(pick)
    [[ -z "$t" ]] && { log "no target ready"; sleep 40; continue; }
    start "$t" "$secs"
  fi
  sleep 20
done
log "waiting for the last slices"
wait
log "campaign done"
