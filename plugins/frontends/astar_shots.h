#pragma once
// The analytic shots of the kinodynamic A* (kinodynamic_astar.h): from a popped node, the OBVP
// cubic to the goal at rest, and the cubic to a narrow passage's entry at the passage velocity.
// A shot is accepted only when it keeps every dynamic limit and the radius range along the whole
// curve AND is collision-free.
#include <Eigen/Core>

#include "plugins/api/planning_problem.h"
#include "plugins/frontends/astar_motion_checker.h"
#include "plugins/frontends/astar_node_pool.h"
#include "plugins/frontends/kinodynamic_astar_config.h"

namespace morphplan {

/** A cubic x(t) = p0 + v0 t + c2 t^2 + c3 t^3, t in [0, T], from a node's state, with its edge
 *  cost (control effort + radius regularisation + w_T T). */
struct CubicShot {
  double T = 0.0, cost = 0.0;
  Eigen::Vector4d c2 = Eigen::Vector4d::Zero(), c3 = Eigen::Vector4d::Zero();
};

/** A passage edge: the cubic shot from the parent to the passage entry, then the straight
 *  constant-velocity, constant-radius segment to the exit (the child's state). */
struct PassageEdge {
  CubicShot shot;
  /** Entry state (position, radius) and its velocity (along the passage axis, radius rate 0). */
  Eigen::Vector4d entry = Eigen::Vector4d::Zero(), entryVel = Eigen::Vector4d::Zero();
  /** Duration of the straight segment, s. */
  double segmentT = 0.0;
};

/** Integral of ((r(t) - rMax) / rMax)^2 along the cubic r(t) = r0 + v0 t + c2 t^2 + c3 t^3 over
 *  [0, T] (composite Simpson; the integrand is a degree-6 polynomial). */
double cubicRadiusIntegral(double r0, double v0, double c2, double c3, double T, double rMax);

/** The shots of one search. */
class AStarShots {
 public:
  /** @param config weights and check counts; @param problem limits and radius range;
   *  @param checker the search's motion checks (outlives this). */
  AStarShots(const KinodynamicAStarConfig& config, const PlanningProblem& problem,
             const AStarMotionChecker& checker);
  /** The shot from `node` (state clearance `startClr`) to `goal` at rest: the OBVP optimum
   *  duration, stretched by fixed factors until the cubic is within every limit and free.
   *  False when none is. */
  bool toGoal(const AStarNode& node, double startClr, const Eigen::Vector4d& goal, CubicShot& out) const;
  /** The cheapest feasible cubic from `node` to the passage entry (edge.entry, edge.entryVel)
   *  over a few durations above the shortest the speed bounds allow; fills edge.shot. */
  bool toPassageEntry(const AStarNode& node, double startClr, PassageEdge& edge) const;

 private:
  const KinodynamicAStarConfig& cfg_;
  const PlanningProblem& pb_;
  const AStarMotionChecker& checker_;
  double rLo_ = 0.0, rHi_ = 0.0, rMax_ = 0.0;
};

}  // namespace morphplan
