#pragma once
// The kinodynamic A*'s checks against the scene's moving obstacles (issue 17): every motion is
// checked at the scene times it is flown. A motion over [t0, t0 + T] is cut into sub-intervals;
// on each, with (p_m, r_m) the state at its mid time, every body point stays within
// s (dt / 2) of where it is at p_m, r_m (s = a bound on |v| + |v_r| over the motion) and the
// obstacle clearance is 1-Lipschitz in p and in r, so
//   clearance >= clearanceLowerBound(p_m, r_m, t_a, t_b) - s (dt / 2)
// over the whole sub-interval. A sub-interval whose bound is below the margin is halved, down
// to kMinStepS; one whose mid state itself violates the margin fails the motion at once.
// Cost: the bound is taken per obstacle, a far one settled by the vertical bounding cylinders
// alone (MovingObstacleSet::obstacleLowerBound), and an obstacle whose bound keeps the margin on
// an interval is not bounded on its sub-intervals (their bounds are no lower). Both culls decide
// as the plain bisection does (tests/frontends/test_astar_time_checker.cpp checks it).
//
// Admissibility: the search's cost (control effort, radius term, w_T per second) does not depend
// on time, and the moving obstacles only remove motions; so the static OBVP heuristic (a lower
// bound of the cost over all motions to the goal, obstacles ignored) stays a lower bound with
// them, whatever the node's time. Waiting costs w_T per second like any other motion.
#include <Eigen/Core>
#include <functional>

#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Time-indexed motion checks of one search (inactive when the scene has no moving
 *  obstacles: every check passes). */
class AStarTimeChecker {
 public:
  /** @param problem the query (collision.moving may be null). */
  explicit AStarTimeChecker(const PlanningProblem& problem);
  /** True when the scene has moving obstacles. */
  bool active() const { return moving_ != nullptr; }
  /** Moving-obstacle clearance of the state s = (x, y, z, r) at scene time t, m (+infinity
   *  when inactive). */
  double stateClearance(const Eigen::Vector4d& s, double t) const;
  /** True when x(t) = p0 + v0 t + u t^2 / 2 over [0, tau], flown from scene time t0, keeps the
   *  margin from every moving obstacle. */
  bool primitiveFree(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& u,
                     double tau, double t0) const;
  /** The same for the cubic x(t) = p0 + v0 t + c2 t^2 + c3 t^3 over [0, T] (limits already
   *  checked: body points move at most v_max + omega_max per second). */
  bool cubicFree(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& c2,
                 const Eigen::Vector4d& c3, double T, double t0) const;
  /** The same for the straight segment x(t) = a + v t over [0, T] at constant radius. */
  bool segmentFree(const Eigen::Vector4d& a, const Eigen::Vector4d& v, double T, double t0) const;

  /** True when a moving obstacle may come within kThreatDistanceM of the margin of state s
   *  over [t, t + kThreatHorizonS]: only there does the search tell apart visits of a cell at
   *  different times (elsewhere the static closed set prunes as before). */
  bool threatened(const Eigen::Vector4d& s, double t) const;
  /** Look-ahead and distance of threatened(), s and m. */
  static constexpr double kThreatHorizonS = 2.0, kThreatDistanceM = 0.5;

  /** Shortest sub-interval before a failing bound counts as a collision, s. */
  static constexpr double kMinStepS = 0.005;

 private:
  /** State at local time s in [0, T]: position (x, y, z, r). */
  using StateAt = std::function<Eigen::Vector4d(double)>;
  bool motionFree(const StateAt& state, double T, double speed, double t0) const;

  const MovingObstacleSet* moving_ = nullptr;
  double margin_ = 0.0;
};

}  // namespace morphplan
