#include "sim/moving_obstacle_rays.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace morphplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Intersects [lo, hi] with the slab lo_k <= o + s d <= hi_k of one axis; false when empty.
bool clipSlab(double o, double d, double lo, double hi, double& sLo, double& sHi) {
  if (d == 0.0) return o >= lo && o <= hi;  // parallel: all or nothing
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  sLo = std::max(sLo, a);
  sHi = std::min(sHi, b);
  return sLo <= sHi;
}

// Roots of a s^2 + 2 b s + c = 0 (a > 0) as an interval; false when there are none.
bool quadraticInterval(double a, double b, double c, double& sLo, double& sHi) {
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  // The numerically stable pair (no cancellation between -b and the root).
  const double q = b >= 0.0 ? -(b + root) : -(b - root);
  double s1 = q / a, s2 = q != 0.0 ? c / q : -b / a;
  if (s1 > s2) std::swap(s1, s2);
  sLo = std::max(sLo, s1);
  sHi = std::min(sHi, s2);
  return sLo <= sHi;
}

}  // namespace

std::optional<RayInterval> lineInterval(const DynamicObstacle& obstacle, const Eigen::Vector3d& centre,
                                        const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d o = origin - centre;
  const Eigen::Vector3d& d = direction;
  double lo = -kInf, hi = kInf;
  bool ok = true;
  switch (obstacle.shape) {
    case DynamicObstacle::Shape::Sphere:
      ok = quadraticInterval(d.squaredNorm(), o.dot(d), o.squaredNorm() - obstacle.radius * obstacle.radius,
                             lo, hi);
      break;
    case DynamicObstacle::Shape::Box:
      for (int k = 0; k < 3 && ok; ++k)
        ok = clipSlab(o[k], d[k], -0.5 * obstacle.size[k], 0.5 * obstacle.size[k], lo, hi);
      break;
    case DynamicObstacle::Shape::Cylinder: {
      ok = clipSlab(o.z(), d.z(), -0.5 * obstacle.height, 0.5 * obstacle.height, lo, hi);
      const double a = d.head<2>().squaredNorm(),
                   c = o.head<2>().squaredNorm() - obstacle.radius * obstacle.radius;
      if (ok && a == 0.0)
        ok = c <= 0.0;  // vertical line: inside the disc or not at all
      else if (ok)
        ok = quadraticInterval(a, o.head<2>().dot(d.head<2>()), c, lo, hi);
      break;
    }
  }
  if (!ok) return std::nullopt;
  return RayInterval{lo, hi};
}

std::optional<double> rayHitDistance(const DynamicObstacle& obstacle, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction, double maxRangeM, double timeS) {
  const Eigen::Vector3d centre = obstacle.centreAt(timeS);
  // Cheap rejection: the ray's segment cannot reach the bounding sphere.
  const double along = (centre - origin).dot(direction), reach = obstacle.boundingRadius();
  if (along < -reach || along > maxRangeM + reach) return std::nullopt;
  const std::optional<RayInterval> in = lineInterval(obstacle, centre, origin, direction);
  if (!in || in->exit < 0.0) return std::nullopt;  // missed, or wholly behind the origin
  const double s = std::max(in->entry, 0.0);
  if (s > maxRangeM) return std::nullopt;
  return s;
}

MovingObstacleRays::MovingObstacleRays(std::vector<DynamicObstacle> obstacles)
    : obstacles_(std::move(obstacles)) {}

std::optional<LabelledRayHit> MovingObstacleRays::nearest(const Eigen::Vector3d& origin,
                                                          const Eigen::Vector3d& direction, double maxRangeM,
                                                          double timeS) const {
  std::optional<LabelledRayHit> best;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const double reach = best ? best->rangeM : maxRangeM;
    const std::optional<double> d = rayHitDistance(obstacles_[i], origin, direction, reach, timeS);
    if (d && (!best || *d < best->rangeM)) best = LabelledRayHit{*d, static_cast<int>(i)};
  }
  return best;
}

LabelledRayIntersector MovingObstacleRays::intersector(std::shared_ptr<const MovingObstacleRays> rays) {
  return [rays = std::move(rays)](const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                  double maxRangeM, double timeS) {
    return rays->nearest(origin, direction, maxRangeM, timeS);
  };
}

}  // namespace morphplan
