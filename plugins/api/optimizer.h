#pragma once
// The trajectory-optimizer concept: a warm start from any front-end to a smooth trajectory.
#include <memory>
#include <string>

#include "core/frontend_result.h"
#include "core/trajectory.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Result of an optimizer run (unverified: verification is a separate stage). */
struct OptimizerResult {
  PlanStatus status = PlanStatus::OptimizerFailed;
  PiecewiseTrajectory trajectory;
  int iterations = 0;
  double cost = 0.0;
  double wallTimeS = 0.0;
  std::string message;
};

/** The weights of an optimizer's objective that the pipeline's metrics share, so that the
 *  reported costs (sorr, time_cost, total_cost) are those of the objective that was minimised.
 *  The defaults are the paper's (a = 3, w_T = 1, heading 0). */
struct ObjectiveWeights {
  /** a of the SORR term. */
  double sorrWeight = 3.0;
  /** w_T of the time cost. */
  double timeWeight = 1.0;
  /** Heading of the attitude R(a) the trajectory is flown with, rad. */
  double yaw = 0.0;
};

class TrajectoryOptimizer;
/** Unique ownership of an optimizer instance. */
using TrajectoryOptimizerPtr = std::unique_ptr<TrajectoryOptimizer>;

/** A registered trajectory optimizer. Only optimize() must be written; the two queries below
 *  let the pipeline measure and retry without knowing the optimizer's parameter block. */
class TrajectoryOptimizer {
 public:
  virtual ~TrajectoryOptimizer() = default;
  /** Optimizes from the front-end's path; honours problem.timeBudgetS. */
  virtual OptimizerResult optimize(const PlanningProblem& problem, const FrontEndResult& warmStart) = 0;
  /** The objective weights in use (default: ObjectiveWeights{}, the paper's). */
  virtual ObjectiveWeights objectiveWeights() const { return {}; }
  /** A copy whose constraint-penalty weights are `factor` (> 0) times this one's, everything
   *  else equal: the pipeline's retry after a failed verification. The default, nullptr, means
   *  the optimizer has no stiffer variant; the pipeline then retries this instance only when
   *  the problem itself changes (a margin widened after a collision). */
  virtual TrajectoryOptimizerPtr withPenaltiesRaised(double /*factor*/) const { return nullptr; }
};

}  // namespace morphplan
