#!/usr/bin/env bash
# Makes the README's viewer screenshots with the same page and browser tooling as the tests:
#   docs/images/viewer_narrow_gaps.png  shape-adaptive vs max-size plans on the default narrow-gap scene
#   docs/images/viewer_geb079.png       a shape-adaptive plan along the corridor of configs/maps/geb079.bt
#   docs/images/viewer_fly.png          a `morphplan fly` log (the flight tests' room, depth camera, no prior)
#   docs/images/viewer_crossing.png     a shape-adaptive plan through the `crossing` preset's moving obstacles
#   bash scripts/viewer_screenshots.sh [BUILD_DIR]      (default: build; needs chromium and viewer/dist)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
BIN=$BUILD/bin/morphplan
[ -x "$BIN" ] || { echo "error: $BIN: not built (cmake --build $BUILD --target morphplan_cli)" >&2; exit 2; }
BIN=$(realpath "$BIN")
[ -f viewer/dist/viewer.js ] || (cd viewer && npm ci --no-audit --no-fund && npm run build) >&2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p docs/images
status=0

# Narrow gaps: the preset's default scene (seed 1), both radius modes, robot shown where the
# adaptive plan is smallest. The pipelines' own front-end first; when it finds no path in both
# modes, OMPL RRT-Connect (the front-end is named in the page's metrics).
plan_both() {  # plan_both [--frontend NAME]
  "$BIN" plan --scene "$WORK/narrow_gaps.yaml" --pipeline configs/pipelines/shape_adaptive.yaml --seed 1 \
      --out "$WORK/shape_adaptive.json" "$@" >&2 &&
  "$BIN" plan --scene "$WORK/narrow_gaps.yaml" --pipeline configs/pipelines/max_size.yaml --seed 1 \
      --out "$WORK/max_size.json" "$@" >&2
}
"$BIN" scene generate --preset narrow_gaps --seed 1 --out "$WORK" >&2
if plan_both || { echo "viewer_screenshots: retrying narrow_gaps with --frontend ompl_rrtconnect" >&2;
                  plan_both --frontend ompl_rrtconnect; }; then
  (cd "$WORK" && "$BIN" view shape_adaptive.json max_size.json --scene narrow_gaps.yaml --out narrow_gaps.html) >&2
  node tests/viewer/screenshot.mjs "$WORK/narrow_gaps.html" docs/images/viewer_narrow_gaps.png \
    --time min_r --view fit --colour plan --size 1400x900
else
  echo "error: the planner did not solve narrow_gaps (seed 1) in both modes: viewer_narrow_gaps.png not made" >&2
  status=1
fi

# geb079: start and goal at the ends of the corridor (free for r_max: `morphplan check`);
# voxels above 1.8 m (the ceiling) hidden.
"$BIN" plan --scene configs/maps/geb079.bt --pipeline configs/pipelines/shape_adaptive.yaml --seed 1 \
  --start -4,0,1.0 --goal 27,0,1.0 --out "$WORK/geb079.json" >&2 || status=1
if [ -f "$WORK/geb079.json" ]; then
  "$BIN" view "$WORK/geb079.json" --out "$WORK/geb079.html" >&2
  node tests/viewer/screenshot.mjs "$WORK/geb079.html" docs/images/viewer_geb079.png \
    --time 0.5 --clip 1.8 --look "11.5,0,0.6:-0.5,-1,1.1:11" --size 1400x900
fi
# A flight: the wall revealed as the robot approaches it, committed trajectories, events.
if "$BIN" fly --scene tests/viewer/fixtures/fly_room.yaml --pipeline configs/pipelines/shape_adaptive.yaml \
    --controller geometric --sensor configs/sensors/depth_camera.yaml --horizon 6 --max-time 20 --seed 7 \
    --out "$WORK/flight" >&2 || [ -f "$WORK/flight/fly.json" ]; then
  "$BIN" view --fly "$WORK/flight" --scene tests/viewer/fixtures/fly_room.yaml --out "$WORK/fly.html" >&2
  node tests/viewer/screenshot.mjs "$WORK/fly.html" docs/images/viewer_fly.png \
    --time 0.42 --look "3.2,0,0.8:-0.9,-1.1,1.0:6.5" --size 1400x900
else
  status=1
fi

# Moving obstacles: the crossing preset (seed 1), the plan and the spheres at the same time.
"$BIN" scene generate --preset crossing --seed 1 --out "$WORK" >&2
if "$BIN" plan --scene "$WORK/crossing.yaml" --pipeline configs/pipelines/shape_adaptive.yaml --seed 1 \
    --out "$WORK/crossing.json" >&2; then
  (cd "$WORK" && "$BIN" view crossing.json --scene crossing.yaml --out crossing.html) >&2
  node tests/viewer/screenshot.mjs "$WORK/crossing.html" docs/images/viewer_crossing.png \
    --time 0.45 --view fit --size 1400x900
else
  status=1
fi
exit $status
