#!/usr/bin/env bash
# plan_ab.sh OLD_BIN NEW_BIN FIRST LAST OUT: per narrow_gaps seed s, `plan` with the old and the new
# binary one after the other (order alternating by seed parity); scenes and field caches shared.
set -u
OLD=$1; NEW=$2; FIRST=$3; LAST=$4; OUT=$5
ROOT=$(cd "$(dirname "$0")/../.." && pwd)  # the checkout whose configs/ are used
mkdir -p "$OUT/scenes" "$OUT/cache" "$OUT/json"
echo "start $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" > "$OUT/log.txt"
: > "$OUT/times.tsv"
for s in $(seq "$FIRST" "$LAST"); do
  d="$OUT/scenes/$s"; mkdir -p "$d"
  [ -f "$d/done" ] || { "$NEW" scene generate --preset narrow_gaps --seed "$s" --out "$d" >/dev/null && touch "$d/done"; }
  scene=$(ls "$d"/*.yaml | head -1)
  order="old new"; [ $((s % 2)) -eq 1 ] && order="new old"
  for side in $order; do
    bin=$OLD; [ $side = new ] && bin=$NEW
    out=$("$bin" plan --scene "$scene" --pipeline "$ROOT/configs/pipelines/shape_adaptive.yaml" --seed "$s" \
      --timings --cache "$OUT/cache" --out "$OUT/json/${s}_$side.json" 2>&1)
    rc=$?
    fe=$(echo "$out" | awk '$1=="timing"&&$2=="frontend_s"{print $3}')
    op=$(echo "$out" | awk '$1=="timing"&&$2=="optimizer_s"{print $3}')
    ve=$(echo "$out" | awk '$1=="timing"&&$2=="verification_s"{print $3}')
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$s" "$side" "$rc" "$fe" "$op" "$ve" >> "$OUT/times.tsv"
  done
done
echo "end $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$OUT/log.txt"
