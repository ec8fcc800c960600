#include "pipeline/replanner.h"

#include <algorithm>
#include <chrono>

#include "pipeline/plan_pipeline.h"
#include "pipeline/sensed_obstacles.h"

namespace morphplan {

Replanner::Replanner(RobotModelPtr robot, PipelineConfig pipeline, const PluginRegistry& registry,
                     double periodS, double deadlineS)
    : robot_(std::move(robot)),
      pipeline_(std::move(pipeline)),
      registry_(registry),
      periodS_(periodS),
      deadlineS_(deadlineS) {
  PlanningProblem probe;
  probe.robot = robot_;
  probe.radiusMode = pipeline_.radiusMode;
  probe.fixedRadius = pipeline_.fixedRadius;
  lowerRadius_ = probe.lowerRadius();
  upperRadius_ = probe.upperRadius();
}

PlanningProblem Replanner::makeProblem(const KnownMap& map, const StitchState& start,
                                       const Eigen::Vector3d& goal, double goalRadius,
                                       std::uint64_t seed) const {
  PlanningProblem problem;
  problem.scene = map.planningScene();
  problem.robot = robot_;
  problem.radiusMode = pipeline_.radiusMode;
  problem.fixedRadius = pipeline_.fixedRadius;
  problem.limits = pipeline_.limits;
  problem.safetyMargin = pipeline_.safetyMargin;
  problem.sampling = pipeline_.sampling;
  if (pipeline_.usePayload) problem.payload = pipeline_.payload ? pipeline_.payload : Payload{};
  applyStartState(problem, start);
  // The servo may lag the reference by a hair: the start must lie in the mode's radius range.
  problem.startRadius = std::clamp(problem.startRadius, lowerRadius_, upperRadius_);
  problem.goalPosition = goal;
  problem.goalRadius = std::clamp(goalRadius, lowerRadius_, upperRadius_);
  problem.collision.field = map.field();
  problem.collision.clearance = map.clearance();
  problem.collision.checker = map.checker();
  problem.timeBudgetS = pipeline_.frontendTimeBudgetS;
  problem.seed = seed;
  if (!moving_.empty()) setProblemMovingObstacles(problem, moving_);
  return problem;
}

ReplanResult Replanner::plan(const KnownMap& map, const StitchState& start, const Eigen::Vector3d& goal,
                             double goalRadius, std::uint64_t seed) const {
  ReplanResult result;
  const auto t0 = std::chrono::steady_clock::now();
  PlanningProblem problem = makeProblem(map, start, goal, goalRadius, seed);
  PlanRunOptions options;
  // The pre-check floods the whole map at r_min: too slow for 10 Hz, and a failed plan is
  // handled by the loop (safe stop) anyway.
  options.reachabilityCheck = false;
  PlanRunResult run = runPlanPipeline(problem, pipeline_, registry_, options);
  if (run.record.status == PlanStatus::StartInCollision) {
    // A new return (or noise) inside the margin of where the robot already is: without a
    // margin it can still back out along an exactly verified (collision-free) trajectory.
    problem.safetyMargin = 0.0;
    run = runPlanPipeline(problem, pipeline_, registry_, options);
  }
  result.latencyS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.status = toString(run.record.status);
  if (!run.success()) return result;
  if (deadlineS_ > 0.0 && result.latencyS > deadlineS_) {
    result.status = "late";
    return result;
  }
  result.success = true;
  result.trajectory = run.record.trajectory;
  // The stop that branches off at the next commit time, checked on the same (current) map.
  const StitchState branch = stateAt(result.trajectory, periodS_, start.timeS);
  const PlanningProblem stopProblem = makeProblem(map, branch, goal, goalRadius, seed);
  result.safeStop = planSafeStop(stopProblem, branch);
  return result;
}

SafeStopResult Replanner::stopFrom(const KnownMap& map, const StitchState& start) const {
  const PlanningProblem problem = makeProblem(map, start, start.p, start.r, 1);
  return planSafeStop(problem, start);
}

}  // namespace morphplan
