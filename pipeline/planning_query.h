#pragma once
// A planning query: a scene, the robot and a pipeline turned into the PlanningProblem every
// front-end and optimizer receives (start and goal resolved, collision models built).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "pipeline/pipeline_config.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Command-line overrides of a planning query. */
struct QueryOverrides {
  std::optional<Eigen::Vector3d> start, goal;
  std::optional<std::uint64_t> seed;
  /** Distance field cache folder (--cache DIR or MORPHPLAN_CACHE_DIR); none: no cache. */
  std::optional<std::string> cacheDir;
};

/** Builds the planning query for a scene, robot and pipeline: start/goal from the scene or the
 *  overrides (InputError when neither gives them, or they lie outside the bounds), radius mode and
 *  limits from the pipeline, payload when the pipeline enables it, collision models built. The
 *  front-end budget is the pipeline's `time_budget_s.frontend`. */
PlanningProblem makePlanningProblem(ScenePtr scene, RobotModelPtr robot, const PipelineConfig& pipeline,
                                    const QueryOverrides& overrides = {});

}  // namespace morphplan
