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

// The coarse single-pose sweep level in tolerances: the verifier's unrefined steps (<= 1 cm of
// travel, plus the attitude) mostly fit four 3 mm tolerances.
constexpr double kCoarseSweepFactor = 4.0;

}  // namespace

GroupedCollisionSearch::GroupedCollisionSearch(const FclCollisionChecker& checker, const Scene* scene,
                                               const std::vector<double>& inflations, double sweepTolerance)
    : checker_(checker), sweepTolerance_(sweepTolerance) {
  const BodyShape& shape = checker.shape();
  halfHeight_ = 0.5 * shape.height;
  if (shape.payload) {
    const Payload& pl = *shape.payload;
    payloadRadius_ = pl.offset.norm() + (pl.shape == Payload::Shape::Box
                                             ? 0.5 * pl.size.norm()
                                             : std::hypot(0.5 * pl.size.x(), 0.5 * pl.size.z()));
  }
  if (!scene) return;
  if (sweepTolerance_ > 0.0)
    for (double level : {sweepTolerance_, kCoarseSweepFactor * sweepTolerance_}) {
      swept_.push_back(std::make_unique<FclCollisionChecker>(*scene, grownShape(shape, level)));
      sweepLevels_.push_back(level);
    }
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
  return first(poses, {}, 0, poses.size(), 0, fclQueries).index;
}

GroupedCollisionSearch::Hit GroupedCollisionSearch::firstSweptCollision(const std::vector<BodyPose>& poses,
                                                                        const std::vector<double>& sweeps,
                                                                        std::size_t begin,
                                                                        std::size_t& fclQueries) const {
  return first(poses, sweeps, begin, poses.size(), 0, fclQueries);
}

GroupedCollisionSearch::Hit GroupedCollisionSearch::single(const std::vector<BodyPose>& poses,
                                                           const std::vector<double>& sweeps, std::size_t j,
                                                           std::size_t& fclQueries) const {
  const auto at = static_cast<std::ptrdiff_t>(j);
  const double sweep = j < sweeps.size() ? sweeps[j] : 0.0;
  auto exact = [&] {
    ++fclQueries;
    return checker_.inCollision(poses[j]);
  };
  if (!(sweep > 0.0) || swept_.empty()) {
    if (exact()) return {at, false};
    return sweep > 0.0 ? Hit{at, true} : Hit{};
  }
  // The smallest level covering the sweep; its grown body contains the exact one, so a free
  // grown body clears the pose and its interval in one query.
  std::size_t level = 0;
  while (level < sweepLevels_.size() && sweepLevels_[level] < sweep) ++level;
  const bool covered = level < sweepLevels_.size();
  if (covered) {
    ++fclQueries;
    if (!swept_[level]->inCollision(sweptPose(poses[j], static_cast<int>(level)))) return {};
  }
  // Not cleared: a pose collision, or a contact between poses (for the caller to refine when the
  // sweep is above the tolerance; conservative when it is not).
  if (exact()) return {at, false};
  return {at, true, covered ? static_cast<int>(level) : -1};
}

GroupedCollisionSearch::Hit GroupedCollisionSearch::first(const std::vector<BodyPose>& poses,
                                                          const std::vector<double>& sweeps,
                                                          std::size_t begin, std::size_t end,
                                                          std::size_t level, std::size_t& fclQueries) const {
  if (level >= levels_.size()) {
    for (std::size_t j = begin; j < end; ++j)
      if (const Hit hit = single(poses, sweeps, j, fclQueries); hit.index >= 0) return hit;
    return {};
  }
  const double delta = levels_[level];
  // Pose j's reach from the reference: its spread plus its sweep to the next pose.
  auto reach = [&](std::size_t j, std::size_t m) {
    return spread(poses[j], poses[m]) + (j < sweeps.size() ? sweeps[j] : 0.0);
  };
  std::size_t i = begin;
  while (i < end) {
    // Reference near the middle of the window: move it forward by up to delta / 2, and
    // keep it only if every pose before it is within delta of it.
    std::size_t m = i;
    while (m + 1 < end && reach(m + 1, i) <= 0.5 * delta) ++m;
    for (std::size_t j = i; j <= m; ++j)
      if (reach(j, m) > delta) {
        m = i;
        break;
      }
    std::size_t e = m + 1;
    while (e < end && reach(e, m) <= delta) ++e;
    if (e - i < 2 || reach(i, m) > delta) {
      if (const Hit hit = single(poses, sweeps, i, fclQueries); hit.index >= 0) return hit;
      ++i;
      continue;
    }
    BodyPose grown = poses[m];
    grown.radius += delta;
    ++fclQueries;
    if (inflated_[level]->inCollision(grown)) {
      const Hit hit = first(poses, sweeps, i, e, level + 1, fclQueries);
      if (hit.index >= 0) return hit;
    }
    i = e;
  }
  return {};
}

}  // namespace morphplan
