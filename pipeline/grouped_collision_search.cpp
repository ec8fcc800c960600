#include "pipeline/grouped_collision_search.h"

#include <algorithm>
#include <cmath>

namespace morphplan {
namespace {

// The shape grown by delta on every side (the cylinder's radius grows with the pose).
BodyShape grownShape(const BodyShape& shape, double delta) {
  BodyShape grown = shape;
  grown.height += 2.0 * delta;
  if (grown.payload) {
    Payload& pl = *grown.payload;
    if (pl.shape == Payload::Shape::Box) {
      pl.size.array() += 2.0 * delta;
    } else {
      pl.size.x() += 2.0 * delta;
      pl.size.z() += 2.0 * delta;
    }
  }
  return grown;
}

}  // namespace

GroupedCollisionSearch::GroupedCollisionSearch(const FclCollisionChecker& checker, const Scene* scene,
                                               const std::vector<double>& inflations)
    : checker_(checker) {
  const BodyShape& shape = checker.shape();
  halfHeight_ = 0.5 * shape.height;
  if (shape.payload) {
    const Payload& pl = *shape.payload;
    payloadRadius_ = pl.offset.norm() + (pl.shape == Payload::Shape::Box
                                             ? 0.5 * pl.size.norm()
                                             : std::hypot(0.5 * pl.size.x(), 0.5 * pl.size.z()));
  }
  if (!scene) return;
  for (double delta : inflations) {
    if (!(delta > 0.0)) continue;
    inflated_.push_back(std::make_unique<FclCollisionChecker>(*scene, grownShape(shape, delta)));
    levels_.push_back(delta);
  }
}

double GroupedCollisionSearch::spread(const BodyPose& a, const BodyPose& b) const {
  const double rho = std::max(std::hypot(a.radius, halfHeight_), payloadRadius_);
  return (a.position - b.position).norm() + (a.rotation - b.rotation).norm() * rho +
         std::max(0.0, a.radius - b.radius);
}

std::ptrdiff_t GroupedCollisionSearch::firstCollision(const std::vector<BodyPose>& poses,
                                                      std::size_t& fclQueries) const {
  return first(poses, 0, poses.size(), 0, fclQueries);
}

std::ptrdiff_t GroupedCollisionSearch::first(const std::vector<BodyPose>& poses, std::size_t begin,
                                             std::size_t end, std::size_t level,
                                             std::size_t& fclQueries) const {
  auto exact = [&](std::size_t j) {
    ++fclQueries;
    return checker_.inCollision(poses[j]);
  };
  if (level >= levels_.size()) {
    for (std::size_t j = begin; j < end; ++j)
      if (exact(j)) return static_cast<std::ptrdiff_t>(j);
    return -1;
  }
  const double delta = levels_[level];
  std::size_t i = begin;
  while (i < end) {
    // Reference near the middle of the window: move it forward by up to delta / 2, and
    // keep it only if every pose before it is within delta of it.
    std::size_t m = i;
    while (m + 1 < end && spread(poses[m + 1], poses[i]) <= 0.5 * delta) ++m;
    for (std::size_t j = i; j < m; ++j)
      if (spread(poses[j], poses[m]) > delta) {
        m = i;
        break;
      }
    std::size_t e = m + 1;
    while (e < end && spread(poses[e], poses[m]) <= delta) ++e;
    if (e - i < 2) {
      if (exact(i)) return static_cast<std::ptrdiff_t>(i);
      i = e;
      continue;
    }
    BodyPose grown = poses[m];
    grown.radius += delta;
    ++fclQueries;
    if (inflated_[level]->inCollision(grown)) {
      const std::ptrdiff_t hit = first(poses, i, e, level + 1, fclQueries);
      if (hit >= 0) return hit;
    }
    i = e;
  }
  return -1;
}

}  // namespace morphplan
