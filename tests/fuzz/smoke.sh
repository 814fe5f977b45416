#!/usr/bin/env bash
# Fixed-time libFuzzer run of one target (ctest's fuzz_smoke_* entries; tools/fuzz.sh for long
# runs): new inputs go to a scratch folder, the checked-in seeds and the real files are read only.
# usage: smoke.sh TARGET_EXE SECONDS DICT CORPUS_DIR...
set -euo pipefail
exe=$1 secs=${WMRNAV_FUZZ_SECONDS:-$2} dict=$3  # the environment overrides the configured seconds
shift 3
work=$(mktemp -d "${TMPDIR:-/tmp}/wmrnav_fuzz_corpus.XXXXXX")
trap 'rm -rf "$work"' EXIT
dirs=()
for d in "$@"; do [[ -d "$d" ]] && dirs+=("$d"); done
"$exe" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2560 -max_len=65536 \
  -dict="$dict" -print_final_stats=1 "$work" "${dirs[@]}"
