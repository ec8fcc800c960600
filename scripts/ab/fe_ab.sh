#!/usr/bin/env bash
# fe_ab.sh OLD NEW OUT ROUNDS: bench frontends (kinodynamic_astar, pillars, max_size, 20 seeds)
# at 20/40/80 m, old and new alternated per length and round.
OLD=$1; NEW=$2; OUT=$3; R=${4:-2}
mkdir -p "$OUT"; echo "start $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" > "$OUT/log.txt"
for r in $(seq 1 "$R"); do for L in 20 40 80; do
  order="old new"; [ $((r % 2)) -eq 0 ] && order="new old"
  for side in $order; do b=$OLD; [ $side = new ] && b=$NEW
    nice -n 10 "$b" bench frontends --frontends kinodynamic_astar --preset pillars --length $L --mode max_size \
      --runs 20 --seed 1 --cache "$OUT/cache" --out "$OUT/${side}_${L}_$r" > /dev/null 2>&1
    echo "round $r L $L $side rc $? $(date -u +%T) load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$OUT/log.txt"
  done; done; done
