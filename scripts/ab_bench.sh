#!/usr/bin/env bash
# ab_bench.sh OLD_ROOT NEW_ROOT OUT [ROUNDS] [RUNS]: Release builds in OLD_ROOT/build and NEW_ROOT/build;
# kernels and `bench table1` of two builds, alternated
# round by round in one run, so the machine's swings hit both alike.
set -u
# Then: /usr/bin/python3 scripts/ab_report.py OUT
OLD=$1; NEW=$2; OUT=$3; ROUNDS=${4:-3}; RUNS=${5:-100}
FILTER='BM_AStarNarrowGapsAdaptive|BM_AStarPillarsMaxSize|BM_GuideBuildNarrowGaps|BM_Clearance48Near|BM_ClearancePayloadNear|BM_FieldQueryGradient|BM_FclContact|BM_MincoSetParameters/(20|40)|BM_MincoEnergyGradient/(20|40)|BM_ObjectiveWithSafety/20|BM_OptimizeDefaultScene/0|BM_VerifyDefaultScene/0|BM_NmpcRtiIteration/20|BM_PlanToJson20s'
mkdir -p "$OUT"
echo "start $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" > "$OUT/log.txt"
for r in $(seq 1 "$ROUNDS"); do
  for side in old new; do
    root=$OLD; [ $side = new ] && root=$NEW
    "$root/build/bench/morphplan_kernels" --benchmark_filter="$FILTER" --benchmark_min_time=0.2 \
      --benchmark_format=json > "$OUT/kernels_${side}_$r.json" 2>/dev/null
    "$root/build/bin/morphplan" bench table1 --runs "$RUNS" --seed 1 --pipelines "$root/configs/pipelines" \
      --out "$OUT/table1_${side}_$r" > /dev/null 2>&1
    echo "round $r $side done $(date -u +%T) load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$OUT/log.txt"
  done
done
