#!/usr/bin/env bash
# Submits a `wmrnav bench` sweep to Slurm: an array job of N shards (sweep.sbatch) and a merge
# job (merge.sbatch) that starts when every shard succeeded and builds OUT/benchmark.db and
# OUT/report/index.html. Prints the two job ids.
#
#   benchmarks/slurm/submit.sh CONFIG OUT N [extra sbatch options, e.g. --partition=cpu]
#
# OUT must be on a file system every node sees. The wmrnav on PATH (or $WMRNAV_BIN) runs the
# shards; sbatch exports the environment (WMRNAV_DATA_DIR, WMRNAV_PLUGIN_PATH, ...) to the jobs.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if (($# < 3)); then
  sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
config=$(readlink -f "$1")
out=$2
n=$3
shift 3
[[ -f "$config" ]] || { echo "submit.sh: no such config: $config" >&2; exit 2; }
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: N must be a positive integer, got '$n'" >&2; exit 2; }
mkdir -p "$out"
out=$(readlink -f "$out")
# Fail here rather than on the nodes when the CLI is missing.
command -v "${WMRNAV_BIN:-wmrnav}" >/dev/null ||
  { echo "submit.sh: '${WMRNAV_BIN:-wmrnav}' not found (put <prefix>/bin on PATH or set WMRNAV_BIN)" >&2; exit 2; }
export WMRNAV_BIN=$(readlink -f "$(command -v "${WMRNAV_BIN:-wmrnav}")")
sweep=$(sbatch --parsable --array="0-$((n - 1))" --chdir="$out" "$@" "$here/sweep.sbatch" "$config" "$out")
sweep=${sweep%%;*}
merge=$(sbatch --parsable --dependency="afterok:$sweep" --kill-on-invalid-dep=yes --chdir="$out" \
  "$@" "$here/merge.sbatch" "$out")
merge=${merge%%;*}
echo "submitted: shards $sweep (array 0-$((n - 1))), merge $merge -> $out/report/index.html"
