#pragma once
// Exact verification of an optimised trajectory: dense samples (<= 1 cm of travel and <= 5 ms
// apart, and close enough that no body point moves more than the sweep tolerance between them),
// every pose (p, r, R from flatness) through the FCL checker for body and payload, grown by the
// sweep tolerance so the bodies between the poses are covered too, every dynamic limit with a
// small tolerance. A trajectory is a success only after this passes.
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
  /** Inflations (m, decreasing) of the grouped collision pre-check (grouped_collision_search.h);
   *  empty = one FCL query per pose. Either way the verdict is the per-pose exact one. */
  std::vector<double> windowInflations{0.10, 0.03};
  /** Largest distance, m, any body point may move between two checked poses (sweep_bound.h):
   *  the sampling is refined until it holds, and each pose is checked grown by it, so the
   *  verdict covers the whole trajectory, not only its samples. A body closer than this to an
   *  obstacle between two poses fails (conservative). 0: the poses only. */
  double sweepTolerance = 0.003;
};

/** Outcome; on failure names the check and where it failed. */
struct VerificationResult {
  bool passed = false;
  /** The failed check's name, one of verificationCheckNames() (verification_checks.h):
   *  "collision", "payload_collision", "moving_obstacles", "max_vel", "max_acc", "max_radius_rate",
   *  "max_radius_acc", "radius_range", "endpoint", "empty" (empty when passed). */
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
 *  payload when the problem has one) and, when the scene has moving obstacles, the body against
 *  them at every pose's scene time with a conservative sweep in time between the poses
 *  (moving_obstacle_sweep.h): the named checks of verification_checks.h in their
 *  table's order, the collision checks through the grouped FCL search of
 *  grouped_collision_search.h (exact: the first colliding pose is the same as with one query
 *  per pose). */
VerificationResult verifyTrajectory(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory,
                                    const VerificationOptions& options = {});

}  // namespace morphplan
