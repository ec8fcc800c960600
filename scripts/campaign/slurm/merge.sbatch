#!/usr/bin/env bash
# The merge of a sharded benchmark, queued by submit.sh after the whole array succeeded
# (--dependency=afterok:<array job>).   sbatch merge.sbatch OUT N
# Writes OUT/merged (the unsharded tables) and its markdown to OUT/merge.stdout.
#SBATCH --job-name=morphplan-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=/dev/null
set -euo pipefail
out=$1 n=$2
dirs=()
for i in $(seq 1 "$n"); do dirs+=("$out/shard-$i"); done
exec "${MORPHPLAN:-morphplan}" bench merge "${dirs[@]}" --out "$out/merged" >"$out/merge.stdout" 2>"$out/merge.stderr"
