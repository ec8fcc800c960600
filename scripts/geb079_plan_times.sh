#!/usr/bin/env bash
# Whole `morphplan plan` process on geb079_demo, old and new binaries alternated, the new one
# without a cache, with a cold cache (emptied first) and with a warm one:
#   bash scripts/geb079_plan_times.sh OLD_BIN NEW_BIN OUT_DIR [ROUNDS]
# Writes OUT_DIR/times.csv (round, variant, wall_s, user_s, status, frontend_s); ratios are
# meant to be taken within one run (docs/BENCHMARKS.md).
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 OLD_BIN NEW_BIN OUT_DIR [ROUNDS]" >&2; exit 2; }
old=$1 new=$2 out=$3 rounds=${4:-5}
root=$(cd "$(dirname "$0")/.." && pwd)
scene=$root/configs/scenes/geb079_demo.yaml pipeline=$root/configs/pipelines/default.yaml
mkdir -p "$out"
cache=$out/cache
echo "round,variant,wall_s,user_s,status,frontend_s" >"$out/times.csv"
for r in $(seq 1 "$rounds"); do
  for v in old new_nocache new_cold new_warm; do
    args=(plan --scene "$scene" --pipeline "$pipeline" --out "$out/plan.json")
    case $v in
      old) bin=$old ;;
      new_nocache) bin=$new ;;
      new_cold) bin=$new; rm -rf "$cache"; args+=(--cache "$cache") ;;
      new_warm) bin=$new; args+=(--cache "$cache") ;;
    esac
    # The plan's exit code (1 when not verified) is recorded through its status line.
    /usr/bin/time -f "%e %U" -o "$out/time.txt" "$bin" "${args[@]}" >"$out/stdout.txt" 2>/dev/null || true
    status=$(awk '$1 == "status" {print $2; exit}' "$out/stdout.txt")
    frontend=$(awk '$1 == "frontend_time_s" {print $2}' "$out/stdout.txt")
    # GNU time puts "Command exited with non-zero status N" before the figures.
    read -r wall user < <(tail -1 "$out/time.txt")
    echo "$r,$v,$wall,$user,$status,${frontend:-nan}" >>"$out/times.csv"
  done
done
