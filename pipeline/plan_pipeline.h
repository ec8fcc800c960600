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
  /** Verification sampling and tolerances. */
  VerificationOptions verification;
  /** Progress lines on stderr. */
  bool verbose = false;
};

/** Everything a run produced. */
struct PlanRunResult {
  /** The plan JSON content. */
  PlanRecord record;
  /** Optimizer result of the last attempt. */
  OptimizerResult optimizer;
  /** Verification of the last attempt. */
  VerificationResult verification;
  /** Optimizer attempts made (0 with --frontend-only or a front-end failure). */
  int attempts = 0;
  /** Whole run wall time, s. */
  double wallTimeS = 0.0;
  bool success() const { return record.status == PlanStatus::Success; }
};

/** Runs the pipeline on a prepared problem (collision models built; its timeBudgetS is the
 *  front-end budget). Optimizer keys read here: `verify_retries` (default 2) and
 *  `retry_weight_factor` (default 10): after a failed verification the optimizer is rebuilt with
 *  `penalty_scale` multiplied by the factor, while the total budget lasts. */
PlanRunResult runPlanPipeline(const PlanningProblem& problem, const PipelineConfig& pipeline,
                              const PluginRegistry& registry, const PlanRunOptions& options = {});

/** Builds the problem (makePlanningProblem) and runs it. */
PlanRunResult runPlanPipeline(ScenePtr scene, RobotModelPtr robot, const PipelineConfig& pipeline,
                              const PluginRegistry& registry, const QueryOverrides& overrides,
                              const PlanRunOptions& options = {});

/** The metric weights (sorr_weight, time_weight, yaw) the pipeline's optimizer uses, so the
 *  reported costs are the optimised objective's. */
MetricOptions metricOptionsFor(const PipelineConfig& pipeline);

/** YAML -> JSON for parameter blocks (numbers and booleans typed, the rest strings). */
nlohmann::json yamlToJson(const YAML::Node& node);

}  // namespace morphplan
