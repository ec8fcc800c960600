#!/usr/bin/env bash
# Shards 1..3 of a bench, merged (in shuffled order), give the unsharded tables byte for byte,
# timing columns aside.   shard_merge.sh MORPHPLAN BENCH SCRATCH
set -euo pipefail
cli=$1 bench=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/bench_args.sh"
rm -rf "$scratch" && mkdir -p "$scratch"
if [ "$bench" = table1 ]; then
  generous_pipelines "$here/../.." "$scratch/pipelines"
  export CAMPAIGN_PIPELINES=$scratch/pipelines
fi
mapfile -t args < <(bench_args "$bench")
"$cli" bench "$bench" "${args[@]}" --out "$scratch/whole" >/dev/null 2>"$scratch/whole.err"
for i in 1 2 3; do
  "$cli" bench "$bench" "${args[@]}" --shard "$i/3" --out "$scratch/shard$i" >/dev/null 2>"$scratch/shard$i.err"
done
if grep -q ',timeout,' "$scratch/whole"/*.csv; then
  echo "error: a run timed out: the comparison would prove nothing" >&2
  exit 1
fi
# A shard alone is not the whole: its tables must differ (so the comparison can fail).
if /usr/bin/python3 "$here/compare_tables.py" "$scratch/whole" "$scratch/shard1" >/dev/null 2>&1; then
  echo "error: shard 1/3 alone gave the unsharded tables" >&2
  exit 1
fi
"$cli" bench merge "$scratch/shard3" "$scratch/shard1" "$scratch/shard2" --out "$scratch/merged" >/dev/null
/usr/bin/python3 "$here/compare_tables.py" "$scratch/whole" "$scratch/merged"
