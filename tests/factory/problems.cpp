#include "tests/factory/problems.h"

#include "tests/factory/files.h"
#include "tests/factory/presets.h"

namespace morphplan::test {

PipelineConfig shippedPipeline(const std::string& fileName) {
  return loadPipeline(sourcePath("configs/pipelines/" + fileName));
}

PlanningProblem makeProblem(const ScenePtr& scene, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                            RadiusMode mode, double budgetS, std::uint64_t seed) {
  PipelineConfig cfg;
  cfg.path = "test";
  cfg.radiusMode = mode;
  cfg.frontendTimeBudgetS = budgetS;
  QueryOverrides o;
  o.start = start;
  o.goal = goal;
  o.seed = seed;
  return makePlanningProblem(scene, testRobot(), cfg, o);
}

PlanningProblem makeProblem(const ScenePtr& scene, const PipelineConfig& pipeline, std::uint64_t seed) {
  QueryOverrides o;
  o.seed = seed;
  return makePlanningProblem(scene, testRobot(), pipeline, o);
}

FrontEndResult straightFrontEndPath(int lastIndex) {
  FrontEndResult fe;
  fe.status = PlanStatus::Success;
  for (int i = 0; i <= lastIndex; ++i) {
    Waypoint w;
    w.t = i;
    w.p = Eigen::Vector3d(0.5 + 0.5 * i, 0.0, 1.0);
    w.r = 0.2;
    fe.waypoints.push_back(w);
  }
  return fe;
}

}  // namespace morphplan::test
