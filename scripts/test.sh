#!/usr/bin/env bash
# The whole test suite:
#   0. every C++ file formatted by the root .clang-format (scripts/format.sh --check);
#   1. Release build (-Wall -Wextra -Wshadow -Werror) and every test (ctest), browser tests included;
#   2. the same tree built with AddressSanitizer + UndefinedBehaviorSanitizer, and the tests
#      that cover every loader and every plugin run in it (any report fails the run);
#   3. each libFuzzer target for a short fixed number of executions (RUNS, default 5000, each
#      target capped at FUZZ_SECONDS, default 180 s; see docs/RELIABILITY.md for the sizing).
# SKIP_SANITIZE=1 / SKIP_FUZZ=1 skip stages 2 / 3 for quick local runs.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# LeakSanitizer is on: any leak, memory error or undefined behaviour fails the sanitizer stage.
# (The OMPL 1.5.2 leaks in LazyPRM and SST are worked around in the front-ends, see
# docs/RELIABILITY.md.)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}

echo "== formatting" >&2
bash scripts/format.sh --check

echo "== release build and tests" >&2
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMORPHPLAN_WERROR=ON >&2
cmake --build build -j"$JOBS" >&2
ctest --test-dir build --output-on-failure -j"$JOBS" --timeout 900

# Stage 2 builds only what its tests need (a full second build would double CI time) and runs
# the areas that together reach every loader and every plugin: fuzz (the regression replay and
# seed corpus through the scene, octree, pipeline, robot and plan JSON loaders), bad_inputs (the
# sanitized CLI on the whole bad-input corpus), robot, trajectory, registry, collision,
# frontends (every front-end), optimizer and control (every controller). Timing-based areas
# (budgets, determinism) stay in stage 1: sanitizers slow code down unevenly. The registry-driven
# grids (label grid, tests/grid/) stay in stage 1 too: minutes under ASan, while every plugin
# they run is already exercised here by frontends, optimizer and control.
SANITIZE_LABELS=${SANITIZE_LABELS:-"^(fuzz|bad_inputs|robot|trajectory|registry|collision|frontends|optimizer|control|scene)$"}
SANITIZE_TARGETS=${SANITIZE_TARGETS:-"morphplan_cli test_fuzz_regressions test_bad_inputs test_robot test_trajectory test_scene test_registry test_collision test_frontends test_optimizer test_control"}

if [ "${SKIP_SANITIZE:-0}" != "1" ]; then
  echo "== sanitizer build (address,undefined) and tests" >&2
  start=$(date +%s)
  # Warnings are errors in stage 1; here they are not: g++ 12 with ASan instrumentation reports
  # -Wmaybe-uninitialized inside libstdc++'s std::regex/std::function (a known false positive of
  # instrumented builds), and this stage exists to run the sanitizers, not to judge warnings.
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMORPHPLAN_SANITIZE=address,undefined \
    -DMORPHPLAN_BUILD_BENCHMARKS=OFF -DMORPHPLAN_WERROR=OFF >&2
  targets=()
  # The target list is read once: piping it into `grep -q` under pipefail fails the pipe.
  known_targets=$(cmake --build build-sanitize --target help)
  for t in $SANITIZE_TARGETS; do
    # Areas that do not exist (yet) have no target; skip them rather than fail the build.
    if grep -qE "^\.\.\. $t( |$)" <<<"$known_targets"; then targets+=("$t"); fi
  done
  echo "== sanitizer targets: ${targets[*]}" >&2
  cmake --build build-sanitize -j"$JOBS" --target "${targets[@]}" >&2
  ctest --test-dir build-sanitize --output-on-failure -j"$JOBS" --timeout 1800 -L "$SANITIZE_LABELS"
  echo "== sanitizer stage: $(( $(date +%s) - start )) s" >&2
fi

if [ "${SKIP_FUZZ:-0}" != "1" ]; then
  echo "== fuzzing (${RUNS:-5000} executions per target, at most ${FUZZ_SECONDS:-180} s each)" >&2
  start=$(date +%s)
  RUNS=${RUNS:-5000} FUZZ_SECONDS=${FUZZ_SECONDS:-180} bash scripts/fuzz.sh
  echo "== fuzz stage: $(( $(date +%s) - start )) s" >&2
fi
