#pragma once
// The collision and bounds checks of the kinodynamic A* (kinodynamic_astar.h): states,
// constant-acceleration primitives, cubic shots and straight passage segments, each swept against
// the full-shape clearance with the safety margin, the whole body inside the scene bounds.
#include <Eigen/Core>

#include "collision/shape_clearance.h"
#include "plugins/api/planning_problem.h"
#include "state_spaces/full_shape_validity_checker.h"

namespace morphplan {

/** Motion checks of one search; holds the clearance with the search's skip margin. */
class AStarMotionChecker {
 public:
  /** @param problem the query (its collision models must be set); @param checkNum minimum
   *  uniform checks per motion, ends included (check_num). */
  AStarMotionChecker(const PlanningProblem& problem, int checkNum);
  /** Clearance of the state s = (x, y, z, r), m; -1e9 when the body leaves the bounds. */
  double stateClearance(const Eigen::Vector4d& s) const;
  /** Whether stateClearance(s) >= the safety margin (the same answer, fewer field queries). */
  bool stateFree(const Eigen::Vector4d& s) const;
  /** The same with the problem's exact clearance (no skip margin: passage centring), m. */
  double exactStateClearance(const Eigen::Vector3d& p, double r) const;
  /** True when the primitive x(t) = p0 + v0 t + u t^2 / 2, t in [0, tau], ending with velocity
   *  v1, keeps the margin; `startClr` is the known clearance of p0 (negative: unknown) and
   *  `endClr` receives the clearance at the end state. */
  bool primitiveFree(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& u,
                     double tau, const Eigen::Vector4d& v1, double startClr, double& endClr) const;
  /** True when the cubic x(t) = p0 + v0 t + c2 t^2 + c3 t^3, t in [0, T], keeps the margin. Its
   *  caller has checked the limits, so body points move at most (v_max + omega_max) per second. */
  bool cubicFree(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& c2,
                 const Eigen::Vector4d& c3, double T, double startClr) const;
  /** True when the straight segment from `a` to `b` at constant radius r keeps the margin. */
  bool segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) const;
  /** The problem's exact full-shape clearance. */
  const ShapeClearance& exactClearance() const { return exact_; }

 private:
  const PlanningProblem& problem_;
  const ShapeClearance& exact_;  // exact values (passage centring)
  ShapeClearance sweep_;         // lower skip margin: primitive, shot and state checks
  BodyExtent extent_;
  Bounds bounds_;
  int checkNum_;
};

}  // namespace morphplan
