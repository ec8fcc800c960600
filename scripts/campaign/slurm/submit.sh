#!/usr/bin/env bash
# Submits a sharded benchmark to Slurm: the shards as a job array (shard.sbatch) and the merge
# as a job that starts only after every shard succeeded (merge.sbatch). See docs/CAMPAIGNS.md.
#
#   scripts/campaign/slurm/submit.sh --shards N --out DIR [--morphplan PATH] [--wait]
#       [--sbatch "extra sbatch options"] -- BENCH [bench options...]
#
# DIR must be on a filesystem every node sees. Prints "array <id>" and "merge <id>"; with --wait,
# returns when the merge has finished, with its exit code (sbatch --wait).
set -euo pipefail
usage() { echo "error: $1" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
shards="" out="" wait=0 extra=""
morphplan=${MORPHPLAN:-}
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards=${2:-}; shift 2 ;;
    --out) out=${2:-}; shift 2 ;;
    --morphplan) morphplan=${2:-}; shift 2 ;;
    --wait) wait=1; shift ;;
    --sbatch) extra=${2:-}; shift 2 ;;
    --) shift; break ;;
    *) usage "$1: unknown option" ;;
  esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || usage "--shards: expected a positive integer, got '$shards'"
[ -n "$out" ] || usage "--out: required"
[ $# -ge 1 ] || usage "BENCH: missing after --"
command -v sbatch >/dev/null || usage "sbatch: not found (Slurm client, Debian's slurm-client)"
if [ -z "$morphplan" ]; then
  morphplan=$(cd "$here/../../.." && pwd)/build/bin/morphplan
  [ -x "$morphplan" ] || morphplan=$(command -v morphplan || true)
fi
[ -x "$morphplan" ] || usage "--morphplan: no morphplan binary found"
export MORPHPLAN
MORPHPLAN=$(cd "$(dirname "$morphplan")" && pwd)/$(basename "$morphplan")
mkdir -p "$out"
out=$(cd "$out" && pwd)
# shellcheck disable=SC2086  # $extra is a list of sbatch options
array=$(sbatch --parsable $extra --chdir "$out" --array "1-$shards" "$here/shard.sbatch" "$out" "$@")
array=${array%%;*}
echo "array $array"
waitflag=()
if [ "$wait" = 1 ]; then waitflag=(--wait); fi
rc=0
# shellcheck disable=SC2086
merge=$(sbatch --parsable $extra --chdir "$out" --dependency "afterok:$array" --kill-on-invalid-dep=yes \
  "${waitflag[@]}" "$here/merge.sbatch" "$out" "$shards") || rc=$?
echo "merge ${merge%%;*}"
exit "$rc"
