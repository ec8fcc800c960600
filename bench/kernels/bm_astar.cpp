// Kinodynamic A* kernels: the guide grid build (radius-aware Dijkstra), the narrow-passage
// finder, and whole front-end queries (narrow_gaps adaptive, pillars max-size). CPU time is the
// figure to read on the shared VM.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/planning_query.h"
#include "plugins/frontends/guide_distance_field.h"
#include "plugins/frontends/kinodynamic_astar.h"
#include "plugins/frontends/narrow_passage.h"
#include "state_spaces/full_shape_validity_checker.h"

namespace {

using namespace morphplan;

PlanningProblem problemFor(const std::string& preset, double length, RadiusMode mode) {
  SceneGeneratorOptions o;
  o.length = length;
  auto scene = std::make_shared<Scene>(generateScene(preset, 1, o));
  PipelineConfig cfg;
  cfg.path = "bm_astar";
  cfg.radiusMode = mode;
  cfg.frontendTimeBudgetS = 5.0;
  QueryOverrides q;
  q.start = scene->start->position;
  q.goal = scene->goal->position;
  q.seed = 1;
  return makePlanningProblem(scene, RobotModel::loadDefault(), cfg, q);
}

const PlanningProblem& narrowGaps() {
  static const PlanningProblem pb = problemFor("narrow_gaps", 40.0, RadiusMode::Adaptive);
  return pb;
}

GuideCostModel adaptiveCosts(const PlanningProblem& pb) {
  return GuideCostModel{2.0, pb.lowerRadius(), pb.upperRadius(), pb.robot->maxRadius(), pb.safetyMargin};
}

void BM_GuideBuildNarrowGaps(benchmark::State& state) {
  const PlanningProblem& pb = narrowGaps();
  GuideDistanceField guide;
  for (auto _ : state) {
    guide.build(*pb.collision.field, pb.scene->bounds, pb.goalPosition, 0.2,
                pb.lowerRadius() + pb.safetyMargin, 0.05, adaptiveCosts(pb));
    benchmark::DoNotOptimize(guide.distance(pb.startPosition));
  }
  state.counters["open_cells"] = static_cast<double>(guide.openCells());
}
BENCHMARK(BM_GuideBuildNarrowGaps)->Unit(benchmark::kMillisecond);

void BM_FindPassagesNarrowGaps(benchmark::State& state) {
  const PlanningProblem& pb = narrowGaps();
  GuideDistanceField guide;
  guide.build(*pb.collision.field, pb.scene->bounds, pb.goalPosition, 0.2, pb.lowerRadius() + pb.safetyMargin,
              0.05, adaptiveCosts(pb));
  const ShapeClearance& clr = *pb.collision.clearance;
  const BodyExtent extent = BodyExtent::of(clr);
  const StateClearanceFn sc = [&](const Eigen::Vector3d& p, double r) {
    return extent.inside(pb.scene->bounds, p, r) ? clr.clearance(p, r) : -1e9;
  };
  std::size_t n = 0;
  for (auto _ : state) {
    n = findNarrowPassages(guide, clr, sc, pb.startPosition, pb.goalPosition, NarrowPassageOptions{}).size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["passages"] = static_cast<double>(n);
}
BENCHMARK(BM_FindPassagesNarrowGaps)->Unit(benchmark::kMillisecond);

// Plans `pb` with the default A* once per iteration; reports expansions and success.
void runAStar(benchmark::State& state, const PlanningProblem& pb) {
  KinodynamicAStar astar{KinodynamicAStarConfig{}};
  FrontEndResult res;
  for (auto _ : state) {
    res = astar.plan(pb);
    benchmark::DoNotOptimize(res.stats.cost);
  }
  state.counters["expanded"] = static_cast<double>(res.stats.expandedNodes);
  state.counters["solved"] = res.status == PlanStatus::Success ? 1.0 : 0.0;
}

void BM_AStarNarrowGapsAdaptive(benchmark::State& state) {
  const PlanningProblem& pb = narrowGaps();
  runAStar(state, pb);
}
BENCHMARK(BM_AStarNarrowGapsAdaptive)->Unit(benchmark::kMillisecond);

void BM_AStarPillarsMaxSize(benchmark::State& state) {
  const PlanningProblem pb = problemFor("pillars", static_cast<double>(state.range(0)), RadiusMode::MaxSize);
  runAStar(state, pb);
}
BENCHMARK(BM_AStarPillarsMaxSize)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

}  // namespace
