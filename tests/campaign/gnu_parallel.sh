#!/usr/bin/env bash
# GNU parallel over 4 local shards (scripts/campaign/parallel.sh) gives the unsharded tables.
#   gnu_parallel.sh MORPHPLAN BENCH SCRATCH
set -euo pipefail
cli=$1 bench=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/bench_args.sh"
mapfile -t args < <(bench_args "$bench")
rm -rf "$scratch" && mkdir -p "$scratch"
"$cli" bench "$bench" "${args[@]}" --out "$scratch/whole" >/dev/null 2>"$scratch/whole.err"
# Two jobs at a time, with --sshlogin ":" (this machine in GNU parallel's host list; remote hosts
# need ssh, which this machine has no server for).
bash "$here/../../scripts/campaign/parallel.sh" --shards 4 --jobs 2 --sshlogin : --out "$scratch/campaign" \
  --morphplan "$cli" -- "$bench" "${args[@]}" >/dev/null
[ "$(tail -n +2 "$scratch/campaign/parallel.joblog" | wc -l)" = 4 ] || { echo "error: not 4 jobs" >&2; exit 1; }
/usr/bin/python3 "$here/compare_tables.py" "$scratch/whole" "$scratch/campaign/merged"
