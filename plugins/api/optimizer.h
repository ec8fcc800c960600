#pragma once
// The trajectory-optimizer concept: a warm start from any front-end to a smooth trajectory.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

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

/** A point the optimised trajectory must pass through: a collision-free point of the front-end
 *  path, pinned by the pipeline's repair after a collision (pipeline/attempt_repair.h). */
struct PathPin {
  /** Position, m, on the front-end path. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** Radius there, m (the front-end's; held modes use their held radius). */
  double radius = 0.211;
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
  /** A copy that makes its trajectory pass through `pins` (in any order; each is matched to its
   *  place along the front-end path), everything else equal: the pipeline's repair of a retry
   *  after a collision, which changes the problem where the contact was. The default, nullptr,
   *  means the optimizer cannot pin; the pipeline then retries as without the repair. */
  virtual TrajectoryOptimizerPtr withPins(const std::vector<PathPin>& /*pins*/) const { return nullptr; }
};

}  // namespace morphplan
