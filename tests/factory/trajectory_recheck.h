#pragma once
// An independent re-check of a returned trajectory, written apart from pipeline/'s verifier:
// dense samples along the whole trajectory, every pose (body and payload, attitude from
// flatness) through an exact FCL checker, the dynamic limits, the radius range and the end
// states. Tests use it so that "verified" never rests on the code under test alone.
#include <memory>
#include <string>

#include "collision/fcl_checker.h"
#include "core/trajectory.h"
#include "plugins/api/planning_problem.h"

namespace morphplan::test {

/** Outcome of recheckTrajectory. */
struct RecheckResult {
  /** True when every check held at every sample. */
  bool passed = true;
  /** The first failure, e.g. "payload collision at t = 3.215 s, p = (...), r = 0.150". */
  std::string failure;
  /** Poses checked with FCL. */
  std::size_t poses = 0;
};

/** A fresh exact checker for the problem's scene and body (payload included when the problem
 *  has one), independent of the one the pipeline used. */
std::shared_ptr<FclCollisionChecker> independentChecker(const PlanningProblem& problem);

/** Re-checks `trajectory` for `problem` with `checker`: samples at most `maxTravel` m of travel
 *  and 5 ms apart from t = 0 to the end (the end included), limits within 5 % (the verifier's
 *  tolerance for penalty methods), radius within 1 mm of the mode's range, start and goal
 *  within 1 mm. `yaw` is the heading of the attitude. */
RecheckResult recheckTrajectory(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory,
                                const FclCollisionChecker& checker, double yaw = 0.0,
                                double maxTravel = 0.01);

/** The same with the problem's own checker. */
RecheckResult recheckTrajectory(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory);

}  // namespace morphplan::test
