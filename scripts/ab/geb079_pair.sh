#!/usr/bin/env bash
# Paired old/new, cold and warm cache, alternated per round: OLD NEW OUT ROUNDS
set -u
old=$1 new=$2 out=$3 rounds=$4
root=$(cd "$(dirname "$0")/../.." && pwd)  # the checkout whose configs/ are used
scene=$root/configs/scenes/geb079_demo.yaml pipeline=$root/configs/pipelines/default.yaml
mkdir -p "$out"; echo "round,variant,wall_s,user_s,sys_s,minflt,status,load1" > "$out/pair.csv"
for bin in old new; do b=${!bin}; "$b" plan --scene "$scene" --pipeline "$pipeline" --cache "$out/cache_$bin" --out "$out/p.json" >/dev/null 2>&1; done
for r in $(seq 1 "$rounds"); do
  for v in old_cold new_cold old_warm new_warm; do
    bin=${v%_*}; kind=${v#*_}; b=${!bin}
    cache=$out/cache_$bin
    [ "$kind" = cold ] && cache=$out/cold_$bin && rm -rf "$cache"
    /usr/bin/time -f "%e %U %S %R" -o "$out/t.txt" "$b" plan --scene "$scene" --pipeline "$pipeline" --cache "$cache" --out "$out/p.json" >"$out/o.txt" 2>/dev/null
    st=$(awk '$1=="status"{print $2; exit}' "$out/o.txt")
    read -r w u s f < <(tail -1 "$out/t.txt")
    echo "$r,$v,$w,$u,$s,$f,$st,$(cut -d' ' -f1 /proc/loadavg)" >> "$out/pair.csv"
  done
done
