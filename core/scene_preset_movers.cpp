// Moving obstacles that cross a corridor along y, for the crossing preset and for narrow_gaps
// and pillars with --moving-obstacles.
#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/scene_generator.h"

namespace morphplan::detail {
namespace {

// A random shape a little smaller than the corridor's gaps are wide apart: spheres, boxes and
// upright cylinders of 0.2-0.4 m half size.
DynamicObstacle randomShape(SceneRng& rng) {
  DynamicObstacle o;
  const double pick = rng.unit();
  if (pick < 0.4) {
    o.shape = DynamicObstacle::Shape::Sphere;
    o.radius = roundMm(rng.uniform(0.25, 0.4));
  } else if (pick < 0.7) {
    o.shape = DynamicObstacle::Shape::Box;
    o.size = Eigen::Vector3d(roundMm(rng.uniform(0.3, 0.6)), roundMm(rng.uniform(0.3, 0.6)),
                             roundMm(rng.uniform(0.4, 1.0)));
  } else {
    o.shape = DynamicObstacle::Shape::Cylinder;
    o.radius = roundMm(rng.uniform(0.2, 0.35));
    o.height = roundMm(rng.uniform(0.6, 1.6));
  }
  return o;
}

double halfWidthY(const DynamicObstacle& o) {
  return o.shape == DynamicObstacle::Shape::Box ? 0.5 * o.size.y() : o.radius;
}

bool clearOfWalls(double x, double halfSize, const CrosserRegion& region) {
  for (double wx : region.avoidX)
    if (std::abs(x - wx) < region.keepOut + halfSize) return false;
  return true;
}

}  // namespace

void addCorridorCrossers(Scene& s, int count, double speedMps, const CrosserRegion& region,
                         std::uint64_t seed, const std::string& prefix) {
  if (count <= 0) return;
  if (!(region.xMax > region.xMin))
    throw InputError("movingObstacles", "the corridor is too short for crossers");
  SceneRng rng(seed);
  const double yLo = s.bounds.min.y(), yHi = s.bounds.max.y();
  for (int i = 0; i < count; ++i) {
    DynamicObstacle o = randomShape(rng);
    o.name = prefix + std::to_string(i);
    const double half = halfWidthY(o), bound = o.boundingRadius();
    double x = region.xMin;
    for (int attempt = 0; attempt < 1000; ++attempt) {
      x = roundMm(rng.uniform(region.xMin, region.xMax));
      if (clearOfWalls(x, bound, region)) break;
    }
    ObstacleMotion& m = o.motion;
    m.kind = ObstacleMotion::Kind::Bounce;
    // The centre bounces between the sides, so the whole shape stays inside the corridor.
    m.boxMin = Eigen::Vector3d(x, yLo + half, region.z);
    m.boxMax = Eigen::Vector3d(x, yHi - half, region.z);
    m.start = Eigen::Vector3d(x, roundMm(rng.uniform(m.boxMin.y(), m.boxMax.y())), region.z);
    const double direction = rng.unit() < 0.5 ? -1.0 : 1.0;
    m.velocity = Eigen::Vector3d(0.0, direction * speedMps, 0.0);
    o.validate(o.name);
    s.dynamicObstacles.push_back(o);
  }
}

}  // namespace morphplan::detail
