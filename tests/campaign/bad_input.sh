#!/usr/bin/env bash
# Bad --shard values and bad merges are exit 2 with one line naming the option or folder.
#   bad_input.sh MORPHPLAN SCRATCH
set -uo pipefail
cli=$1 scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch"
fail=0
# expect "<what>" "<text the one line must contain>" command...
expect() {
  local what=$1 needle=$2
  shift 2
  "$@" >/dev/null 2>"$scratch/err"
  local rc=$?
  local lines
  lines=$(wc -l <"$scratch/err")
  if [ "$rc" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "error: $needle" "$scratch/err"; then
    echo "FAIL $what: exit $rc, stderr: $(cat "$scratch/err")" >&2
    fail=1
  else
    echo "ok $what: $(cat "$scratch/err")"
  fi
}
c=(--samples 40 --n-theta 8 --n-l 1)
for bad in 0/4 5/4 x 1/0 -1/4 2/ /3 1/4/2; do
  for bench in collision table1 frontends figure8; do
    expect "bench $bench --shard $bad" "--shard: " "$cli" bench "$bench" --shard "$bad" --out "$scratch/o"
  done
done
"$cli" bench collision "${c[@]}" --shard 1/2 --out "$scratch/c1" >/dev/null 2>&1
"$cli" bench collision "${c[@]}" --shard 2/2 --out "$scratch/c2" >/dev/null 2>&1
"$cli" bench collision "${c[@]}" --seed 9 --shard 2/2 --out "$scratch/c2seed" >/dev/null 2>&1
"$cli" bench collision "${c[@]}" --shard 2/3 --out "$scratch/c2of3" >/dev/null 2>&1
f=(--speeds 1.5,2.0 --laps 1 --controllers geometric)
"$cli" bench figure8 "${f[@]}" --shard 1/2 --out "$scratch/f1" >/dev/null 2>&1
"$cli" bench figure8 "${f[@]}" --shard 2/2 --out "$scratch/f2" >/dev/null 2>&1
# Shard 1's runs relabelled as shard 2: overlapping shards.
mkdir -p "$scratch/f1as2" && sed 's|^shard: 1/2$|shard: 2/2|' "$scratch/f1/shard.yaml" >"$scratch/f1as2/shard.yaml"
mkdir -p "$scratch/empty"
expect "merge: missing shard" "$scratch/c1: shard 2/2 is missing" "$cli" bench merge "$scratch/c1" --out "$scratch/m"
expect "merge: shard twice" "$scratch/c1: shard 1/2 again" "$cli" bench merge "$scratch/c1" "$scratch/c2" "$scratch/c1" --out "$scratch/m"
expect "merge: other bench" "$scratch/f2: holds bench figure8" "$cli" bench merge "$scratch/c1" "$scratch/f2" --out "$scratch/m"
expect "merge: other options" "$scratch/c2seed: was run with other options" "$cli" bench merge "$scratch/c1" "$scratch/c2seed" --out "$scratch/m"
expect "merge: other shard count" "$scratch/c2of3: is shard 2/3" "$cli" bench merge "$scratch/c1" "$scratch/c2of3" --out "$scratch/m"
expect "merge: overlapping shards" "$scratch/f1as2: shard 2/2 holds run 0" "$cli" bench merge "$scratch/f1" "$scratch/f1as2" --out "$scratch/m"
expect "merge: not a bench folder" "$scratch/empty: no shard.yaml" "$cli" bench merge "$scratch/c1" "$scratch/empty" --out "$scratch/m"
expect "merge: no such folder" "$scratch/nope: no shard.yaml" "$cli" bench merge "$scratch/nope" --out "$scratch/m"
# The good merge of the same folders works (so the cases above fail for their own reason).
"$cli" bench merge "$scratch/c2" "$scratch/c1" --out "$scratch/m" >/dev/null || { echo "FAIL good merge" >&2; fail=1; }
"$cli" bench merge "$scratch/f2" "$scratch/f1" --out "$scratch/mf" >/dev/null || { echo "FAIL good merge" >&2; fail=1; }
exit $fail
