#!/usr/bin/env bash
# det_pipelines.sh SRC_CONFIGS OUTDIR: copies of the shipped pipelines in which the OMPL front-ends
# stop on a work limit (max_state_checks 4000, generous wall budget), as tests/determinism does, so
# that their output can be compared byte for byte between two binaries.
set -eu
SRC=$1; OUT=$2; mkdir -p "$OUT/configs/pipelines"
for p in "$SRC"/configs/pipelines/*.yaml; do
  n=$(basename "$p")
  case "$n" in
    ompl_*) awk 'BEGIN{fe=0;done=0}
      /^time_budget_s:/ {print "time_budget_s: {frontend: 5.0, optimizer: 1.0, total: 10.0}"; next}
      /^frontend:/ {fe=1}
      fe==1 && !done && /^  params:/ { if ($0 ~ /\{\}/) {print "  params: {max_state_checks: 4000}"} else {print; print "    max_state_checks: 4000"}; done=1; next}
      {print}' "$p" > "$OUT/configs/pipelines/$n" ;;
    *) cp "$p" "$OUT/configs/pipelines/$n" ;;
  esac
done
