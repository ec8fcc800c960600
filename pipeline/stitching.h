#pragma once
// Stitched replans (issue 16): a replan starts from the state the committed trajectory predicts
// at the commit time, and must join it with continuity in position, velocity, acceleration,
// jerk, radius and radius rate. These helpers read that state off a trajectory, write it into a
// planning problem (the optimizer then holds it, PlanningProblem::holdsStartState) and measure
// how well a new trajectory joins an old one. Docs: docs/OPTIMIZER.md, "Stitched starts".
#include <Eigen/Core>

#include "core/trajectory.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** The flat state of a trajectory at one instant, up to jerk (and the radius rate). */
struct StitchState {
  /** Time of the state on the loop's clock, s (trajectory local time + the trajectory's offset). */
  double timeS = 0.0;
  /** Position, velocity, acceleration, jerk (m, m/s, m/s^2, m/s^3). */
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero(),
                  j = Eigen::Vector3d::Zero();
  /** Radius, m, and radius rate, m/s. */
  double r = 0.0, rDot = 0.0;
};

/** The state of `trajectory` at local time `localTimeS` (clamped into [0, T]); timeS is
 *  timeOffsetS + localTimeS (the offset is where the trajectory's t = 0 lies on the clock). */
StitchState stateAt(const PiecewiseTrajectory& trajectory, double localTimeS, double timeOffsetS);

/** Writes the start state into the problem (position, velocity, acceleration, jerk, radius,
 *  rate, start time) and marks it stitched, so the optimizer holds all of it. */
void applyStartState(PlanningProblem& problem, const StitchState& start);

/** Max jump of p, v, a, j, r, rDot between `from` at local time tFrom and `to` at 0: the largest
 *  of the norms |p_to - p_from|, |v_to - v_from|, |a_to - a_from|, |j_to - j_from| and of
 *  |r_to - r_from|, |rDot_to - rDot_from| (absolute, in the units of each). */
double stitchDiscontinuity(const PiecewiseTrajectory& from, double tFrom, const PiecewiseTrajectory& to);

}  // namespace morphplan
