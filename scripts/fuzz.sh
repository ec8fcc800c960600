#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (+ ASan/UBSan) and runs each for a fixed number of
# executions. Any crash input is kept under tests/fuzz/regressions/<target>/, where the regular
# test suite replays it.
#   RUNS=20000 bash scripts/fuzz.sh      # short (CI)
#   RUNS=1000000 bash scripts/fuzz.sh    # long, by hand
#   FUZZ_TARGETS="scene_yaml plan_json" bash scripts/fuzz.sh   # a subset, in that order
# FUZZ_SECONDS caps each target's time; BUILD picks the build dir (default build/fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-20000}
# Hard cap per target, so a slow machine cannot blow the CI time limit (0: no cap).
FUZZ_SECONDS=${FUZZ_SECONDS:-0}
BUILD=${BUILD:-build/fuzz}
read -r -a TARGETS <<<"${FUZZ_TARGETS:-scene_yaml pipeline_yaml robot_model octree_file plan_json}"
# Warnings are judged by the g++ build of test.sh stage 1; clang's instrumented build only fuzzes.
CC=clang CXX=clang++ cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMORPHPLAN_FUZZ=ON \
  -DMORPHPLAN_SANITIZE=address,undefined -DMORPHPLAN_BUILD_BENCHMARKS=OFF -DMORPHPLAN_WERROR=OFF >&2
cmake --build "$BUILD" -j"$(nproc)" --target "${TARGETS[@]/#/fuzz_}" >&2
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${TARGETS[@]}"; do
  work="$BUILD/corpus/$t"
  mkdir -p "$work" "tests/fuzz/regressions/$t"
  cp -n tests/fuzz/corpus/"$t"/* "$work"/ 2>/dev/null || true
  echo "fuzz: $t ($RUNS executions)" >&2
  if ! "$BUILD/tests/fuzz/fuzz_$t" -runs="$RUNS" -max_total_time="$FUZZ_SECONDS" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="tests/fuzz/regressions/$t/" "$work" > "$BUILD/fuzz_$t.log" 2>&1; then
    echo "fuzz: $t FAILED, input kept in tests/fuzz/regressions/$t/ (log: $BUILD/fuzz_$t.log)" >&2
    status=1
  fi
  grep -E "^(#[0-9]+\s+DONE|Done [0-9]+ runs)" "$BUILD/fuzz_$t.log" | tail -1 >&2 || true
done
exit $status
