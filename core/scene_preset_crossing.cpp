// crossing: a 12 x 4 x 3 m corridor cut by one wall with a narrow gap (only a shrunken robot
// fits, as in narrow_gaps) and an open end as the max-size detour; one obstacle sweeps across
// the corridor just before the wall, across the gap's mouth and the open end, and the others
// cross the corridor before and after it, all at the chosen speed (issue 17).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/scene_generator.h"

namespace morphplan::detail {
namespace {

constexpr double kLength = 12.0, kWidth = 4.0, kHeight = 3.0, kFlight = 1.5;
constexpr double kWallThickness = 0.2, kOpenEnd = 1.2, kGapHeight = 0.8, kGapMargin = 0.05;
// The gap guard's line, in front of the wall: room for a robot between it and the wall.
constexpr double kGuardDistance = 1.0;

// Whole voxels wider than a min-size robot with margins and narrower than a max-size one.
long gapVoxels(const SceneGeneratorOptions& o, SceneRng& rng) {
  std::vector<long> counts;
  for (long n = 1; n * o.resolution < 2.0 * o.rMax - 1e-9; ++n)
    if (n * o.resolution > 2.0 * o.rMin + 2.0 * kGapMargin + 1e-9) counts.push_back(n);
  if (counts.empty()) {
    std::ostringstream os;
    os << "no whole number of " << o.resolution << " m voxels lies between 2 r_min + " << 2 * kGapMargin
       << " and 2 r_max";
    throw InputError("resolution", os.str());
  }
  return counts[rng.below(counts.size())];
}

Primitive gappedWall(const SceneGeneratorOptions& o, SceneRng& rng) {
  const double res = o.resolution;
  const long thick = std::max(1L, std::lround(kWallThickness / res)), open = std::lround(kOpenEnd / res);
  const long width = std::lround(kWidth / res);
  const long x0 = std::lround((kLength / 2 + rng.uniform(-0.5, 0.5)) / res) - thick / 2;
  const bool openHigh = rng.unit() < 0.5;
  const long y0 = openHigh ? 0 : open, y1 = openHigh ? width - open : width;
  Primitive wall;
  wall.kind = Primitive::Kind::Wall;
  wall.centre =
      Eigen::Vector3d(gridCoord(x0 + 0.5 * thick, res), gridCoord(0.5 * (y0 + y1), res), kHeight / 2);
  wall.size = Eigen::Vector3d(gridCoord(thick, res), gridCoord(y1 - y0, res), kHeight);
  const long n = gapVoxels(o, rng), gapH = std::lround(kGapHeight / res);
  const long margin = std::lround(0.5 / res);
  const long yLo = std::clamp(std::lround((kWidth / 2 + rng.uniform(-0.5, 0.5)) / res - 0.5 * n), y0 + margin,
                              y1 - margin - n);
  const long zLo = std::lround((kFlight + rng.uniform(-0.2, 0.2)) / res - 0.5 * gapH);
  Primitive::Gap g;
  g.centre =
      Eigen::Vector3d(wall.centre.x(), gridCoord(yLo + 0.5 * n, res), gridCoord(zLo + 0.5 * gapH, res));
  g.width = gridCoord(n, res);
  g.height = gridCoord(gapH, res);
  wall.gaps.push_back(g);
  return wall;
}

}  // namespace

Scene generateCrossing(std::uint64_t seed, const SceneGeneratorOptions& o) {
  requireRange(o.resolution, 0.02, 0.2, "resolution");
  SceneRng rng(seed);
  Scene s;
  s.name = "crossing";
  s.resolution = o.resolution;
  s.bounds.min = Eigen::Vector3d::Zero();
  s.bounds.max = Eigen::Vector3d(kLength, kWidth, kHeight);
  s.start = EndpointState{Eigen::Vector3d(1.0, kWidth / 2, kFlight), o.rMax};
  s.goal = EndpointState{Eigen::Vector3d(kLength - 1.0, kWidth / 2, kFlight), o.rMax};
  s.primitives.push_back(gappedWall(o, rng));
  const double wallX = s.primitives.back().centre.x();
  const int count = o.movingObstacles >= 0 ? o.movingObstacles : 3;
  // The gap guard first, then the others on both sides of the wall (their own stream each).
  CrosserRegion guard;
  guard.xMin = guard.xMax = wallX - kGuardDistance;
  guard.xMax += 1e-9;
  guard.z = kFlight;
  guard.keepOut = 0.0;
  addCorridorCrossers(s, std::min(count, 1), o.obstacleSpeedMps, guard, rng.below(~0ULL), "gap_crosser_");
  CrosserRegion corridor;
  corridor.xMin = s.start->position.x() + 1.5;
  corridor.xMax = s.goal->position.x() - 1.5;
  corridor.z = kFlight;
  corridor.avoidX = {wallX};
  addCorridorCrossers(s, count - 1, o.obstacleSpeedMps, corridor, rng.below(~0ULL), "crosser_");
  finishScene(s);
  return s;
}

}  // namespace morphplan::detail
