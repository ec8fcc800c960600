#!/usr/bin/env bash
# One shard of a sharded benchmark, as one task of a Slurm job array (see docs/CAMPAIGNS.md).
#   sbatch --array=1-N shard.sbatch OUT BENCH [bench options...]
# Task i runs `morphplan bench BENCH ... --shard i/N --out OUT/shard-i` (N = the array's size),
# with its stdout and stderr in OUT/shard-i/bench.stdout and bench.stderr. The binary is
# $MORPHPLAN (exported by submit.sh), else `morphplan` on PATH. Submit with submit.sh, which also
# queues the merge.
#SBATCH --job-name=morphplan-shard
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=/dev/null
set -euo pipefail
out=$1 bench=$2
shift 2
i=${SLURM_ARRAY_TASK_ID:?shard.sbatch must run as an array task (sbatch --array=1-N)}
n=${SLURM_ARRAY_TASK_COUNT:-${SLURM_ARRAY_TASK_MAX:?}}
dir="$out/shard-$i"
mkdir -p "$dir"
exec "${MORPHPLAN:-morphplan}" bench "$bench" "$@" --shard "$i/$n" --out "$dir" >"$dir/bench.stdout" 2>"$dir/bench.stderr"
