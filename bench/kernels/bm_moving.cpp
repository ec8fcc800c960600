// Planning with moving obstacles (issue 17): the whole shape_adaptive pipeline (A* in
// space-time, MINCO with the time-indexed safety term, verification) on a narrow_gaps scene with
// 10 spheres crossing the field at 0.5 m/s, against the same scene static. The target is
// a ratio: moving <= 1.5x static; read the two CPU times of one run together.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/pipeline_config.h"
#include "pipeline/plan_pipeline.h"

namespace {

using namespace morphplan;

std::shared_ptr<Scene> narrowGaps(int movers) {
  SceneGeneratorOptions o;
  o.length = 20.0;
  auto scene = std::make_shared<Scene>(generateScene("narrow_gaps", 1, o));
  const Eigen::Vector3d a = scene->start->position, b = scene->goal->position;
  for (int k = 0; k < movers; ++k) {
    // Evenly along the run, alternately from either side, on the line at about the time a
    // 1 m/s run passes (constant velocity: each crosses the line once).
    const double u = (k + 0.5) / movers, side = k % 2 == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d onLine = a + u * (b - a);
    DynamicObstacle s;
    s.name = "crosser_" + std::to_string(k);
    s.shape = DynamicObstacle::Shape::Sphere;
    s.radius = 0.3;
    s.motion.velocity = Eigen::Vector3d(0.0, -0.5 * side, 0.0);
    const double travel = 0.5 * u * (b - a).norm();  // on the line at t = u * length / 1 m/s
    s.motion.start = onLine + Eigen::Vector3d(0.0, side * travel, 0.0);
    scene->dynamicObstacles.push_back(s);
  }
  return scene;
}

void runPlan(benchmark::State& state, int movers) {
  const std::shared_ptr<Scene> scene = narrowGaps(movers);
  const PipelineConfig pipeline =
      loadPipeline(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/shape_adaptive.yaml");
  const PluginRegistry registry = makeBuiltinRegistry();
  const RobotModelPtr robot = RobotModel::loadDefault();
  int successes = 0, runs = 0;
  for (auto _ : state) {
    const PlanRunResult r = runPlanPipeline(scene, robot, pipeline, registry, {});
    successes += r.success() ? 1 : 0;
    ++runs;
    benchmark::DoNotOptimize(r.record.status);
  }
  state.counters["success_rate"] = runs > 0 ? static_cast<double>(successes) / runs : 0.0;
}

void BM_PlanNarrowGapsStatic(benchmark::State& state) {
  runPlan(state, 0);
}
BENCHMARK(BM_PlanNarrowGapsStatic)->Unit(benchmark::kMillisecond);

void BM_PlanNarrowGapsMoving10(benchmark::State& state) {
  runPlan(state, 10);
}
BENCHMARK(BM_PlanNarrowGapsMoving10)->Unit(benchmark::kMillisecond);

}  // namespace
