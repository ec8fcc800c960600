#pragma once
// Exact verification of an optimised trajectory: dense samples (<= 1 cm of travel and <= 5 ms
// apart), every pose (p, r, R from flatness) through the FCL checker for body and payload, every
// dynamic limit with a small tolerance. A trajectory is a success only after this passes.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/trajectory.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Sampling and tolerances of the verification. */
struct VerificationOptions {
  /** Largest travel between two checked poses, m. */
  double maxTravel = 0.01;
  /** Largest time step between two checked poses, s. */
  double maxStep = 0.005;
  /** Relative tolerance on v, a, r', r'' limits (penalty methods leave small violations):
   *  a limit L passes up to L (1 + tolerance). */
  double dynamicTolerance = 0.05;
  /** Absolute tolerance on the radius range, m. */
  double radiusTolerance = 1e-3;
  /** Tolerance on the boundary states (position m, radius m). */
  double endpointTolerance = 1e-3;
  /** Yaw for the attitude, rad. */
  double yaw = 0.0;
  /** Inflations (m, decreasing) of the grouped collision pre-check, see verifyTrajectory;
   *  empty = one FCL query per pose. Either way the verdict is the per-pose exact one. */
  std::vector<double> windowInflations{0.10, 0.03};
};

/** Outcome; on failure names the check and where it failed. */
struct VerificationResult {
  bool passed = false;
  /** "collision", "payload_collision", "max_vel", "max_acc", "max_radius_rate", "max_radius_acc",
   *  "radius_range", "endpoint", "empty" (empty when passed). */
  std::string failedCheck;
  /** Time and position of the first failure. */
  double time = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** One-line description, e.g. "collision (body) at t = 3.210 s, p = (1.00, 2.00, 1.00)". */
  std::string message;
  /** Poses verified collision-free (or up to the first failure) with FCL. */
  std::size_t posesChecked = 0;
  /** FCL collision queries made (inflated window queries plus single-pose queries). */
  std::size_t fclQueries = 0;
  double wallTimeS = 0.0;
};

/** Verifies `trajectory` for `problem` with problem.collision.checker (whose shape carries the
 *  payload when the problem has one).
 *
 *  Grouped collision check (exact, not an approximation). Poses j of a window are compared
 *  with the window's reference pose m: every body point p_j + R_j x (x in the cylinder of
 *  radius r_j, or on the payload) lies within
 *    delta_j = |p_j - p_m| + ||R_j - R_m||_F rho_j + max(0, r_j - r_m),
 *    rho_j = max(sqrt(r_j^2 + h^2/4), payload bounding radius),
 *  of the reference body (the Frobenius norm bounds the spectral one; a radius above r_m is
 *  scaled back radially, which moves a point by r_j - r_m). The reference body grown by
 *  delta >= max_j delta_j is contained in the cylinder of radius r_m + delta and height
 *  h + 2 delta, with the payload box (cylinder) grown by delta on every side, all at pose m;
 *  its world AABB contains every pose's AABB. So when FCL finds that inflated shape free of
 *  the octree and inside the bounds, every pose of the window is free; otherwise the window is
 *  split (next inflation) and, at the end, every pose is checked on its own. The first
 *  failure reported is therefore the same pose as with one query per pose. */
VerificationResult verifyTrajectory(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory,
                                    const VerificationOptions& options = {});

}  // namespace morphplan
