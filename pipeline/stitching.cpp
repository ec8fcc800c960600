#include "pipeline/stitching.h"

#include <algorithm>
#include <cmath>

namespace morphplan {

StitchState stateAt(const PiecewiseTrajectory& trajectory, double localTimeS, double timeOffsetS) {
  StitchState s;
  const double t = std::clamp(localTimeS, 0.0, trajectory.duration());
  s.timeS = timeOffsetS + t;
  if (trajectory.empty()) return s;
  const Eigen::Vector4d x = trajectory.evaluate(t, 0), v = trajectory.evaluate(t, 1);
  s.p = x.head<3>();
  s.v = v.head<3>();
  s.a = trajectory.evaluate(t, 2).head<3>();
  s.j = trajectory.evaluate(t, 3).head<3>();
  s.r = x(3);
  s.rDot = v(3);
  return s;
}

void applyStartState(PlanningProblem& problem, const StitchState& start) {
  problem.startPosition = start.p;
  problem.startVelocity = start.v;
  problem.startAcceleration = start.a;
  problem.startJerk = start.j;
  problem.startRadius = start.r;
  problem.startRadiusRate = start.rDot;
  problem.startTimeS = start.timeS;
  problem.stitchedStart = true;
}

double stitchDiscontinuity(const PiecewiseTrajectory& from, double tFrom, const PiecewiseTrajectory& to) {
  const StitchState a = stateAt(from, tFrom, 0.0), b = stateAt(to, 0.0, 0.0);
  return std::max({(a.p - b.p).norm(), (a.v - b.v).norm(), (a.a - b.a).norm(), (a.j - b.j).norm(),
                   std::abs(a.r - b.r), std::abs(a.rDot - b.rDot)});
}

}  // namespace morphplan
