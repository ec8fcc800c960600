#pragma once
// The first colliding pose of a dense pose sequence with few FCL queries (exact, not an
// approximation): poses are grouped into windows checked at once with an inflated body.
//
// Poses j of a window are compared with the window's reference pose m: every body point
// p_j + R_j x (x in the cylinder of radius r_j, or on the payload) lies within
//   delta_j = |p_j - p_m| + ||R_j - R_m||_F rho_j + max(0, r_j - r_m),
//   rho_j = max(sqrt(r_j^2 + h^2/4), payload bounding radius),
// of the reference body (the Frobenius norm bounds the spectral one; a radius above r_m is
// scaled back radially, which moves a point by r_j - r_m). The reference body grown by
// delta >= max_j delta_j is contained in the cylinder of radius r_m + delta and height
// h + 2 delta, with the payload box (cylinder) grown by delta on every side, all at pose m;
// its world AABB contains every pose's AABB. So when FCL finds that inflated shape free of
// the octree and inside the bounds, every pose of the window is free; otherwise the window is
// split (next inflation) and, at the end, every pose is checked on its own. The first
// failure reported is therefore the same pose as with one query per pose.
#include <cstddef>
#include <memory>
#include <vector>

#include "collision/fcl_checker.h"
#include "core/scene.h"

namespace morphplan {

/** Grouped first-collision search for one checker and scene. */
class GroupedCollisionSearch {
 public:
  /** @param checker the exact checker (its shape carries the payload, if any; outlives this);
   *  @param scene the scene the inflated checkers are built on (null: no grouping);
   *  @param inflations window inflations, m, decreasing (non-positive ones are skipped; empty:
   *  one query per pose). */
  GroupedCollisionSearch(const FclCollisionChecker& checker, const Scene* scene,
                         const std::vector<double>& inflations);
  /** Index of the first pose where checker.inCollision holds, or -1 when every pose is free.
   *  `fclQueries` is increased by the queries made (window and single-pose). */
  std::ptrdiff_t firstCollision(const std::vector<BodyPose>& poses, std::size_t& fclQueries) const;

 private:
  // Bound on how far any body point of pose a lies from the body of reference pose b.
  double spread(const BodyPose& a, const BodyPose& b) const;
  // Earliest colliding pose in [begin, end) at inflation `level` (levels_.size(): exact).
  std::ptrdiff_t first(const std::vector<BodyPose>& poses, std::size_t begin, std::size_t end,
                       std::size_t level, std::size_t& fclQueries) const;

  const FclCollisionChecker& checker_;
  double halfHeight_ = 0.0, payloadRadius_ = 0.0;
  std::vector<std::unique_ptr<FclCollisionChecker>> inflated_;
  std::vector<double> levels_;
};

}  // namespace morphplan
