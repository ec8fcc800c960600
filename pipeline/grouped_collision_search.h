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
//
// Between poses. Pose j may carry a sweep bound s_j (sweep_bound.h): every body of the
// trajectory between pose j and pose j + 1 lies within s_j of body j. A window then admits pose j
// only when its spread plus s_j fits the inflation, so a free window clears the whole time span
// of its poses, not just the poses; and the last level checks each pose grown by the sweep
// tolerance (or by a coarser sweep level, when its sweep fits that one and the grown body is
// free). A pose whose sweep exceeds the tolerance and is not cleared is returned as a hit between poses for
// the caller to refine (the verifier resamples that interval finer and searches it); a pose that is free
// while its grown body is not is a contact between poses: the check is conservative there, never optimistic.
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
                         const std::vector<double>& inflations, double sweepTolerance = 0.0);
  /** Outcome of a search. */
  struct Hit {
    /** First pose whose (grown) body collides, -1 when all are free. */
    std::ptrdiff_t index = -1;
    /** True when pose `index` itself is free and only its sweep to the next pose may touch. */
    bool betweenPoses = false;
    /** For a hit between poses: the sweep level whose grown body collided (-1: none covered
     *  the sweep). */
    int sweepLevel = -1;
  };
  /** The checker of sweep level `level` (its shape grown by sweepLevel(level)) and the pose
   *  grown to match: what collided at a hit between poses, to name the part. */
  const FclCollisionChecker& sweptChecker(int level) const {
    return *swept_[static_cast<std::size_t>(level)];
  }
  BodyPose sweptPose(const BodyPose& pose, int level) const {
    BodyPose grown = pose;
    grown.radius += sweepLevels_[static_cast<std::size_t>(level)];
    return grown;
  }
  /** First collision of the bodies swept between the poses: sweeps[j] bounds how far the body
   *  moves from pose j before pose j + 1 (<= the sweep tolerance; empty: poses only). */
  Hit firstSweptCollision(const std::vector<BodyPose>& poses, const std::vector<double>& sweeps,
                          std::size_t begin, std::size_t& fclQueries) const;
  /** The sweep tolerance, m. */
  double sweepTolerance() const { return sweepTolerance_; }
  /** Index of the first pose where checker.inCollision holds, or -1 when every pose is free.
   *  `fclQueries` is increased by the queries made (window and single-pose). */
  std::ptrdiff_t firstCollision(const std::vector<BodyPose>& poses, std::size_t& fclQueries) const;

 private:
  // Bound on how far any body point of pose a lies from the body of reference pose b.
  double spread(const BodyPose& a, const BodyPose& b) const;
  // Earliest colliding pose in [begin, end) at inflation `level` (levels_.size(): exact).
  Hit first(const std::vector<BodyPose>& poses, const std::vector<double>& sweeps, std::size_t begin,
            std::size_t end, std::size_t level, std::size_t& fclQueries) const;
  // The last level: pose j exact, then grown by the sweep tolerance when it sweeps.
  Hit single(const std::vector<BodyPose>& poses, const std::vector<double>& sweeps, std::size_t j,
             std::size_t& fclQueries) const;

  const FclCollisionChecker& checker_;
  double halfHeight_ = 0.0, payloadRadius_ = 0.0;
  std::vector<std::unique_ptr<FclCollisionChecker>> inflated_;
  std::vector<double> levels_;
  // Single-pose sweep levels, increasing: the tolerance, and a coarser one that clears the
  // verifier's unrefined steps near obstacles without resampling them.
  std::vector<std::unique_ptr<FclCollisionChecker>> swept_;
  std::vector<double> sweepLevels_;
  double sweepTolerance_ = 0.0;
};

}  // namespace morphplan
