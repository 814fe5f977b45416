#!/usr/bin/env bash
# One shard of a `wmrnav bench` sweep, as a Slurm array task: task i of N runs `--shard i/N`
# (scene x query x time limit x planner, every N-th task; docs/bench-format.md). All shards
# write into the same OUT folder (file names carry the shard). Submitted by submit.sh.
#SBATCH --job-name=wmrnav-bench
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%A_%a.out
# Usage (normally through submit.sh): sbatch --array=0-$((N-1)) sweep.sbatch CONFIG OUT
set -euo pipefail
config=${1:?usage: sweep.sbatch CONFIG OUT}
out=${2:?usage: sweep.sbatch CONFIG OUT}
wmrnav=${WMRNAV_BIN:-wmrnav}
: "${SLURM_ARRAY_TASK_ID:?sweep.sbatch runs as an array job (sbatch --array=0-N)}"
count=${SLURM_ARRAY_TASK_COUNT:?}
# Planners run single-threaded; one CPU per task keeps timings comparable across nodes.
exec "$wmrnav" bench "$config" --out "$out" --shard "$SLURM_ARRAY_TASK_ID/$count" --quiet
