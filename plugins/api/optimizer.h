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

/** A registered trajectory optimizer. */
class TrajectoryOptimizer {
 public:
  virtual ~TrajectoryOptimizer() = default;
  /** Optimizes from the front-end's path; honours problem.timeBudgetS. */
  virtual OptimizerResult optimize(const PlanningProblem& problem, const FrontEndResult& warmStart) = 0;
};

/** Unique ownership of an optimizer instance. */
using TrajectoryOptimizerPtr = std::unique_ptr<TrajectoryOptimizer>;

}  // namespace morphplan
