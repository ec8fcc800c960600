#!/usr/bin/env bash
# kern_ab.sh OLD NEW OUT ROUNDS FILTER: kernels alternated round by round (old, new), JSON per run.
OLD=$1; NEW=$2; OUT=$3; R=$4; F=$5
mkdir -p "$OUT"; echo "start $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" > "$OUT/log.txt"
for r in $(seq 1 "$R"); do for side in old new; do b=$OLD; [ $side = new ] && b=$NEW
  nice -n 10 "$b" --benchmark_filter="$F" --benchmark_min_time=0.3 --benchmark_format=json > "$OUT/${side}_$r.json" 2>/dev/null
  echo "round $r $side $(date -u +%T) load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$OUT/log.txt"; done; done
