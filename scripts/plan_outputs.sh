#!/usr/bin/env bash
# Usage: plan_outputs.sh BIN SRC OUTDIR  — plans every shipped pipeline on a fixed scene set,
# writes JSON with *_time_s keys stripped (timings are wall clock), for byte comparison.
set -u
BIN=$1; SRC=$2; OUT=$3
mkdir -p "$OUT/scenes"
$BIN scene generate --preset narrow_gaps --seed 1 --out "$OUT/scenes/ng1" >/dev/null 2>&1
$BIN scene generate --preset narrow_gaps --seed 7 --out "$OUT/scenes/ng7" >/dev/null 2>&1
$BIN scene generate --preset grasp_transport --seed 1 --out "$OUT/scenes/gt1" >/dev/null 2>&1
$BIN scene generate --preset pillars --seed 1 --out "$OUT/scenes/pl1" >/dev/null 2>&1
for p in "$SRC"/configs/pipelines/*.yaml; do
  pn=$(basename "$p" .yaml)
  for s in ng1/narrow_gaps ng7/narrow_gaps gt1/grasp_transport pl1/pillars; do
    sn=${s%%/*}
    $BIN plan --scene "$OUT/scenes/$s.yaml" --pipeline "$p" --seed 1 --out "$OUT/$pn.$sn.json" >/dev/null 2>"$OUT/$pn.$sn.err"
    echo "$pn $sn rc=$?" >> "$OUT/rc.txt"
  done
  $BIN plan --scene "$SRC/configs/scenes/geb079_demo.yaml" --pipeline "$p" --seed 1 --out "$OUT/$pn.geb.json" >/dev/null 2>"$OUT/$pn.geb.err"
  echo "$pn geb rc=$?" >> "$OUT/rc.txt"
done
for f in "$OUT"/*.json; do
  /usr/bin/python3 - "$f" <<'PY'
import json,sys
def strip(j):
    if isinstance(j,dict): return {k:strip(v) for k,v in j.items() if not k.endswith('_time_s') and k!='path'}
    if isinstance(j,list): return [strip(v) for v in j]
    return j
f=sys.argv[1]; j=json.load(open(f)); json.dump(strip(j),open(f+'.stripped','w'),indent=0,sort_keys=True)
PY
done
