#pragma once
// What every front-end returns and the optimizer consumes.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace morphplan {

/** Outcome of a planning stage. Strings are the plan JSON's `status` values. */
enum class PlanStatus {
  Success,
  NoPath,
  Timeout,
  OutOfNodes,
  StartInCollision,
  GoalInCollision,
  OptimizerFailed,
  VerificationFailed,
  /** Start and goal lie in disconnected free space (collision/reachability.h): no search ran. */
  Unreachable,
  /** The scene has moving obstacles and the front-end cannot plan around them (it knows no
   *  time): a named refusal instead of a silent static plan. */
  DynamicUnsupported,
};

/** "success", "no_path", ... */
const char* toString(PlanStatus status);
/** Exit code of `morphplan plan` for a status: 0 success, 1 otherwise. */
int exitCodeOf(PlanStatus status);

/** A waypoint of a front-end path. */
struct Waypoint {
  /** Time from the start, s. */
  double t = 0.0;
  /** Position, m. */
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  /** Cylinder radius, m. */
  double r = 0.0;
  /** Velocity, m/s, and radius rate, m/s (zero when the front-end does not know them). */
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  double vr = 0.0;
  /** Whether v and vr are known (kinodynamic front-ends) or placeholders. */
  bool hasVelocity = false;
};

/** Statistics of a front-end run. */
struct FrontEndStats {
  std::size_t expandedNodes = 0;
  double wallTimeS = 0.0;
  double cost = 0.0;
  double pathLength = 0.0;
};

/** Result of any front-end. */
struct FrontEndResult {
  PlanStatus status = PlanStatus::NoPath;
  /** Name of the front-end that produced it. */
  std::string frontend;
  /** Time-stamped waypoints from start to goal (empty on failure). */
  std::vector<Waypoint> waypoints;
  FrontEndStats stats;
  /** Human-readable detail for failures. */
  std::string message;
  bool success() const { return status == PlanStatus::Success; }
};

}  // namespace morphplan
