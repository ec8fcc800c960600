#!/usr/bin/env bash
# Runs one benchmark as N shards with GNU parallel, on local cores or on ssh hosts, then merges
# the shards into the unsharded tables (see docs/CAMPAIGNS.md).
#
#   scripts/campaign/parallel.sh --shards N --out DIR [--jobs J] [--sshlogin LOGINS]
#       [--transfer] [--morphplan PATH] -- BENCH [bench options...]
#
# Shard i writes DIR/shard-i (`morphplan bench BENCH ... --shard i/N`, with its stdout and stderr in
# bench.stdout and bench.stderr there); the merge writes DIR/merged and prints its markdown.
# --jobs J        shards at once per host (GNU parallel -j; default: one per core)
# --sshlogin L    GNU parallel's --sshlogin (e.g. "4/node1,4/node2,:"; ":" is this machine). The
#                 morphplan binary must exist at the same path on every host.
# --transfer      the hosts do not share DIR: run in ~/morphplan-campaign on them and copy each
#                 shard folder back (GNU parallel --workdir/--return/--cleanup)
# Exit: 0 merged; 2 bad arguments; otherwise the exit code of the failed shard or of the merge.
set -euo pipefail
usage() { echo "error: $1" >&2; echo "usage: $0 --shards N --out DIR [--jobs J] [--sshlogin L] [--transfer] [--morphplan PATH] -- BENCH [options...]" >&2; exit 2; }
shards="" out="" jobs="100%" sshlogin="" transfer=0
morphplan=${MORPHPLAN:-}
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards=${2:-}; shift 2 ;;
    --out) out=${2:-}; shift 2 ;;
    --jobs) jobs=${2:-}; shift 2 ;;
    --sshlogin) sshlogin=${2:-}; shift 2 ;;
    --transfer) transfer=1; shift ;;
    --morphplan) morphplan=${2:-}; shift 2 ;;
    --) shift; break ;;
    *) usage "$1: unknown option" ;;
  esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || usage "--shards: expected a positive integer, got '$shards'"
[ -n "$out" ] || usage "--out: required"
[ $# -ge 1 ] || usage "BENCH: missing after --"
command -v parallel >/dev/null || { echo "error: parallel: not installed (apt-get install parallel)" >&2; exit 2; }
if [ -z "$morphplan" ]; then
  repo=$(cd "$(dirname "$0")/../.." && pwd)
  morphplan=$repo/build/bin/morphplan
  [ -x "$morphplan" ] || morphplan=$(command -v morphplan || true)
fi
[ -x "$morphplan" ] || usage "--morphplan: no morphplan binary found (build it or pass --morphplan)"
morphplan=$(cd "$(dirname "$morphplan")" && pwd)/$(basename "$morphplan")
bench=$1
shift
mkdir -p "$out"
out=$(cd "$out" && pwd)

# The shard command, quoted once for parallel (which runs it through a shell, on the remote host
# when --sshlogin is given).
cmd=$(printf '%q ' "$morphplan" bench "$bench" "$@")
opts=(--will-cite --halt now,fail=1 -j "$jobs" --joblog "$out/parallel.joblog")
if [ -n "$sshlogin" ]; then opts+=(--sshlogin "$sshlogin"); fi
# Each shard's stdout and stderr stay in its folder (bench.stdout, bench.stderr).
if [ "$transfer" = 1 ]; then
  # Relative folders: created under --workdir on the host, copied back into $out, then removed.
  cd "$out"
  opts+=(--workdir morphplan-campaign --return shard-{} --cleanup)
  dir="shard-{}"
else
  dir="$(printf '%q' "$out")/shard-{}"
fi
parallel "${opts[@]}" "mkdir -p $dir && $cmd --shard {}/$shards --out $dir >$dir/bench.stdout 2>$dir/bench.stderr" \
  ::: $(seq 1 "$shards")
if [ "$transfer" = 1 ] && [ -d "$out/morphplan-campaign" ]; then
  # Jobs that ran on this machine (":") ran in the work folder here, and --return skips them.
  for d in "$out"/morphplan-campaign/shard-*; do [ -d "$d" ] && rm -rf "$out/${d##*/}" && mv "$d" "$out/"; done
  rmdir "$out/morphplan-campaign" 2>/dev/null || true
fi
dirs=()
for i in $(seq 1 "$shards"); do dirs+=("$out/shard-$i"); done
"$morphplan" bench merge "${dirs[@]}" --out "$out/merged"
