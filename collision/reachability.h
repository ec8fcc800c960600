#pragma once
// Free-space connectivity check before any search: can the smallest body get from the start to
// the goal at all? Two best-first floods over the distance field's voxels, one from each end,
// advanced alternately; they meet (reachable) or one runs out (that end is enclosed), so the
// cost follows the smaller side. The test a voxel must pass is a NECESSARY condition for a
// collision-free body pose with its centre in that voxel's box, so the floods over-approximate
// the free configuration space and `unreachable` is never said of a solvable query (the
// argument: docs/FRONTENDS.md, "Reachability pre-check").
#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "collision/distance_field.h"
#include "core/scene.h"

namespace morphplan {

/** Verdict of the free-space connectivity check. */
enum class Reachability { Reachable, StartEnclosed, GoalEnclosed };

/** "reachable", "start_enclosed", "goal_enclosed". */
const char* toString(Reachability verdict);

/** Outcome of checkReachability. */
struct ReachabilityResult {
  /** Reachable also when the check could not decide (time cap, start or goal voxel failing). */
  Reachability verdict = Reachability::Reachable;
  /** e.g. "the goal (5.00, 0.00, 1.00) lies in an enclosed free region of 1.2 m^3"; for a
   *  Reachable verdict empty, or why the check did not decide. */
  std::string message;
  /** Wall time of the check, s. */
  double wallTimeS = 0.0;
  /** Voxels the two floods labelled (passed or rejected). */
  std::size_t visitedCells = 0;
  /** Volume of the enclosed side's free region (voxels x res^3), m^3; 0 when reachable. */
  double enclosedVolumeM3 = 0.0;
  /** True unless one side was proven enclosed. */
  bool reachable() const { return verdict == Reachability::Reachable; }
};

/** Options beyond the body clearance. */
struct ReachabilityOptions {
  /** Cylinder radius r of the body, m. When > bodyClearance, a voxel must also admit a
   *  horizontal segment of half-length r through some centre in its box with every point
   *  outside the occupied voxels (any tilted cylinder's mid-disc contains a horizontal
   *  diameter). 0: the clearance ball only. */
  double horizontalRadiusM = 0.0;
  /** Sub-squares per voxel side tried as the segment's centre (finer: tighter, slower). */
  int centreSubdivisions = 2;
  /** How far the field's occupied voxels may reach beyond the exact checker's obstacles, m
   *  (0 when the field is at the octree's resolution; a coarser field marks whole voxels
   *  occupied). Subtracted from the ball test; a positive value turns the segment test off
   *  (a field-occupied voxel may then be free for the exact checker). */
  double occupancySlackM = 0.0;
  /** Wall-clock cap, s; when reached the verdict is Reachable (undecided). */
  double timeBudgetS = 0.5;
};

/** The radius of the largest ball centred on the body origin inside a cylinder of radius r and
 *  height h in every attitude: min(r, h/2). A collision-free pose has at least this clearance
 *  at its centre. */
double cylinderCentreClearance(double radius, double height);

/** Whether the body, whose centre needs clearance `bodyClearance` (m) from every occupied voxel
 *  (the clearance the body centre needs at the smallest radius, cylinderCentreClearance), can
 *  move from `start` to `goal` inside `bounds` through the free space of `field`. Reads the
 *  field only through voxelDistance(), resolution(), origin(), dimensions(), maxDistance(). */
ReachabilityResult checkReachability(const DistanceField& field, const Bounds& bounds,
                                     const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                     double bodyClearance, const ReachabilityOptions& options = {});

}  // namespace morphplan
