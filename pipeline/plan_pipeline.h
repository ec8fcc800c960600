#pragma once
// One whole planning run: front-end -> optimizer -> exact verification (with optional retries at
// raised penalty weights) -> metrics -> PlanRecord. Used by `morphplan plan` and the benchmarks.
#include <functional>
#include <optional>
#include <string>

#include "core/plan_record.h"
#include "pipeline/planning_query.h"
#include "pipeline/trajectory_metrics.h"
#include "pipeline/trajectory_verifier.h"
#include "plugins/api/optimizer.h"
#include "plugins/api/registry.h"

namespace morphplan {

/** Options of a run beyond the pipeline file. */
struct PlanRunOptions {
  /** --frontend: overrides the pipeline's front-end type (its params are then the defaults,
   *  unless the type matches the pipeline's). */
  std::optional<std::string> frontendType;
  /** Stop after the front-end (`--frontend-only`). */
  bool frontendOnly = false;
  /** Run the reachability pre-check (pipeline/reachability_precheck.h) before the front-end;
   *  off only to test the check against the planners themselves. */
  bool reachabilityCheck = true;
  /** Verification sampling and tolerances. */
  VerificationOptions verification;
  /** Progress lines on stderr. */
  bool verbose = false;
  /** The ignore-motion baseline of issue 17: the front-end and optimizer plan on the scene's
   *  moving obstacles frozen where they are at the start (pipeline/frozen_obstacles.h), the
   *  verification checks the real motion. No effect on a scene without moving obstacles. */
  bool ignoreDynamicObstacles = false;
};

/** Everything a run produced. */
struct PlanRunResult {
  /** The plan JSON content (with the attempts made and the run's wall time). */
  PlanRecord record;
  /** Optimizer result of the last attempt. */
  OptimizerResult optimizer;
  /** Verification of the last attempt. */
  VerificationResult verification;
  /** True when the plan verified. */
  bool success() const { return record.status == PlanStatus::Success; }
};

/** Runs the pipeline on a prepared problem (collision models built; its timeBudgetS is the
 *  front-end budget): build both plugins, refuse a front-end that does not handle the scene's
 *  moving obstacles (PlanStatus::DynamicUnsupported, FrontEnd::handlesMovingObstacles), front-end, optimizer
 * and verification attempts under the pipeline's RetryPolicy (retry k asks the optimizer for a copy with its
 * penalties raised by weight_factor^k; a pinned retry, attempt_repair.h, runs at the base weights), then the
 * metrics with the optimizer's objective weights. */
PlanRunResult runPlanPipeline(const PlanningProblem& problem, const PipelineConfig& pipeline,
                              const PluginRegistry& registry, const PlanRunOptions& options = {});

/** Builds the problem (makePlanningProblem) and runs it. */
PlanRunResult runPlanPipeline(ScenePtr scene, RobotModelPtr robot, const PipelineConfig& pipeline,
                              const PluginRegistry& registry, const QueryOverrides& overrides,
                              const PlanRunOptions& options = {});

}  // namespace morphplan
