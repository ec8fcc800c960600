#pragma once
// Planning problems and pipelines for the tests, built the way `morphplan plan` builds them.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "core/frontend_result.h"
#include "pipeline/pipeline_config.h"
#include "pipeline/planning_query.h"
#include "plugins/api/planning_problem.h"

namespace morphplan::test {

/** A shipped pipeline from configs/pipelines/ (e.g. "shape_adaptive.yaml"), unmodified. */
PipelineConfig shippedPipeline(const std::string& fileName);

/** A query on `scene` with the test robot from start to goal in the given mode, front-end budget
 *  `budgetS` and pipeline defaults otherwise (collision models built). */
PlanningProblem makeProblem(const ScenePtr& scene, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                            RadiusMode mode, double budgetS, std::uint64_t seed = 1);

/** The query of `pipeline` on the scene's own start and goal with the test robot. */
PlanningProblem makeProblem(const ScenePtr& scene, const PipelineConfig& pipeline, std::uint64_t seed = 1);

/** A successful front-end path at 0.5 m/s along y = 0, z = 1 from x = 0.5 m: waypoint i at
 *  (0.5 + 0.5 i, 0, 1) m, t = i s, radius 0.2 m, for i = 0..lastIndex. */
FrontEndResult straightFrontEndPath(int lastIndex);

}  // namespace morphplan::test
