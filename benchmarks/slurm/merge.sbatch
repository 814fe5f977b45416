#!/usr/bin/env bash
# After every shard of sweep.sbatch: one SQLite database from all OMPL logs
# (ompl_benchmark_statistics; Planner Arena reads it) and the report (python/bench_report.py:
# index.md, index.html, figures). Submitted by submit.sh with --dependency=afterok:<array job>.
#SBATCH --job-name=wmrnav-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%j.out
# Usage: sbatch merge.sbatch OUT   (writes OUT/benchmark.db and OUT/report/)
set -euo pipefail
out=${1:?usage: merge.sbatch OUT}
python=${WMRNAV_PYTHON:-/usr/bin/python3}
stats=${WMRNAV_OMPL_BENCHMARK_STATISTICS:-/usr/bin/ompl_benchmark_statistics}
wmrnav=$(command -v "${WMRNAV_BIN:-wmrnav}")
bindir=$(dirname "$(readlink -f "$wmrnav")")
# Installed: <prefix>/bin -> <prefix>/share/wmrnav; build tree: build/ -> build/share/wmrnav.
report=${WMRNAV_REPORT_SCRIPT:-}
for share in "$bindir/../share/wmrnav" "$bindir/share/wmrnav"; do
  if [[ -z "$report" && -f "$share/python/bench_report.py" ]]; then
    report="$share/python/bench_report.py"
  fi
done
[[ -n "$report" ]] || { echo "merge.sbatch: bench_report.py not found next to $wmrnav" >&2; exit 2; }
shopt -s nullglob
logs=("$out"/*.log)
paths=("$out"/*.paths.json)
((${#logs[@]})) || { echo "merge.sbatch: no OMPL logs in $out" >&2; exit 1; }
rm -f "$out/benchmark.db"
"$python" "$stats" -d "$out/benchmark.db" "${logs[@]}" >/dev/null
"$python" "$report" "$out/benchmark.db" "$out/report" --paths "${paths[@]}"
echo "merge: ${#logs[@]} logs -> $out/benchmark.db, report $out/report/index.html"
