// The guide on a large open map (configs/scenes/open_cube_50m.yaml: a 50 m cube at 0.25 m, like
// the scanned map of issue #13): the guide alone towards each of 20 open start/goal pairs, and the
// whole kinodynamic A* front-end over the same pairs, adaptive and max-size (the target:
// adaptive within 2x of max-size). CPU time is the figure to read on the shared VM.
#include <benchmark/benchmark.h>

#include <array>
#include <memory>

#include "core/robot_model.h"
#include "pipeline/pipeline_config.h"
#include "pipeline/planning_query.h"
#include "plugins/frontends/guide_distance_field.h"
#include "plugins/frontends/kinodynamic_astar.h"

namespace {

using namespace morphplan;

// Both ends >= 1 m from every primitive, 20-45 m apart (seeded script, docs/BENCHMARKS.md, session 5).
const std::array<std::array<double, 6>, 20> kPairs = {{
    {3.33, 23.42, 18.95, 31.85, 43.44, 3.59},   {16.53, 24.14, 14.54, 4.62, 46.85, 1.92},
    {36.49, 40.86, 1.83, 38.24, 18.84, 12.20},  {44.76, 45.33, 7.87, 18.32, 26.14, 15.85},
    {6.19, 17.67, 12.80, 44.23, 17.64, 18.60},  {33.70, 47.85, 4.49, 4.23, 47.39, 11.37},
    {4.56, 44.14, 2.11, 24.70, 40.57, 3.92},    {24.97, 17.57, 3.15, 14.53, 37.97, 17.55},
    {15.52, 45.50, 13.52, 28.71, 2.53, 11.62},  {18.00, 31.63, 15.15, 40.10, 18.10, 17.09},
    {30.69, 37.64, 13.28, 35.14, 3.27, 4.46},   {12.94, 43.55, 1.51, 20.65, 14.81, 9.09},
    {46.21, 44.03, 12.52, 13.95, 47.13, 10.68}, {14.31, 9.12, 19.79, 15.49, 29.97, 10.28},
    {31.66, 29.78, 15.25, 7.44, 36.98, 7.06},   {40.73, 12.08, 13.45, 45.80, 34.77, 3.99},
    {28.46, 36.15, 17.75, 8.18, 21.86, 7.32},   {8.95, 31.04, 10.86, 43.88, 27.52, 12.99},
    {14.11, 27.38, 6.20, 36.53, 25.78, 3.97},   {46.74, 32.59, 16.68, 8.43, 30.74, 8.05},
}};

// The shipped adaptive pipeline's query on the open cube (collision models built once).
const PlanningProblem& openCube() {
  static const PlanningProblem pb = [] {
    const std::string src = MORPHPLAN_SOURCE_DIR;
    const ScenePtr scene = loadScene(src + "/configs/scenes/open_cube_50m.yaml");
    const PipelineConfig cfg = loadPipeline(src + "/configs/pipelines/shape_adaptive.yaml");
    return makePlanningProblem(scene, RobotModel::loadDefault(), cfg);
  }();
  return pb;
}

PlanningProblem pairProblem(const PlanningProblem& base, std::size_t i, RadiusMode mode) {
  PlanningProblem pb = base;
  const auto& q = kPairs[i];
  pb.startPosition = Eigen::Vector3d(q[0], q[1], q[2]);
  pb.goalPosition = Eigen::Vector3d(q[3], q[4], q[5]);
  pb.radiusMode = mode;
  return pb;
}

// The guide alone towards every pair's start (adaptive costs), as the A*'s stage 2 builds it.
void BM_GuideOpenCubePairs(benchmark::State& state) {
  const PlanningProblem& base = openCube();
  const GuideCostModel costs{2.0, base.lowerRadius(), base.upperRadius(), base.robot->maxRadius(),
                             base.safetyMargin};
  GuideDistanceField guide;
  double settled = 0.0, opened = 0.0, bytes = 0.0;
  for (auto _ : state) {
    settled = opened = bytes = 0.0;
    for (std::size_t i = 0; i < kPairs.size(); ++i) {
      const PlanningProblem pb = pairProblem(base, i, RadiusMode::Adaptive);
      guide.build(*pb.collision.field, pb.scene->bounds, pb.goalPosition, 0.2,
                  pb.lowerRadius() + pb.safetyMargin, 0.05, costs, pb.startPosition);
      benchmark::DoNotOptimize(guide.distance(pb.startPosition));
      settled += static_cast<double>(guide.settledBlocks());
      opened += static_cast<double>(guide.openedBlocks());
      bytes = std::max(bytes, static_cast<double>(guide.memoryBytes()));
    }
  }
  state.counters["settled_per_pair"] = settled / kPairs.size();
  state.counters["opened_per_pair"] = opened / kPairs.size();
  state.counters["blocks"] = static_cast<double>(guide.dimensions().prod());
  state.counters["peak_bytes"] = bytes;
}
BENCHMARK(BM_GuideOpenCubePairs)->Unit(benchmark::kMillisecond);

// The default A* over the 20 pairs: Arg 0 = adaptive, 1 = max-size.
void BM_AStarOpenCubePairs(benchmark::State& state) {
  const PlanningProblem& base = openCube();
  const RadiusMode mode = state.range(0) == 0 ? RadiusMode::Adaptive : RadiusMode::MaxSize;
  KinodynamicAStar astar{KinodynamicAStarConfig{}};
  double solved = 0.0, expanded = 0.0;
  for (auto _ : state) {
    solved = expanded = 0.0;
    for (std::size_t i = 0; i < kPairs.size(); ++i) {
      const FrontEndResult res = astar.plan(pairProblem(base, i, mode));
      solved += res.status == PlanStatus::Success ? 1.0 : 0.0;
      expanded += static_cast<double>(res.stats.expandedNodes);
    }
  }
  state.counters["solved"] = solved;
  state.counters["expanded"] = expanded;
}
BENCHMARK(BM_AStarOpenCubePairs)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One pair (Arg 0: index), adaptive (Arg 1 = 0) or max-size (1): the per-pair ratios.
void BM_AStarOpenCubePair(benchmark::State& state) {
  const PlanningProblem pb = pairProblem(openCube(), static_cast<std::size_t>(state.range(0)),
                                         state.range(1) == 0 ? RadiusMode::Adaptive : RadiusMode::MaxSize);
  KinodynamicAStar astar{KinodynamicAStarConfig{}};
  FrontEndResult res;
  for (auto _ : state) {
    res = astar.plan(pb);
    benchmark::DoNotOptimize(res.stats.cost);
  }
  state.counters["solved"] = res.status == PlanStatus::Success ? 1.0 : 0.0;
  state.counters["expanded"] = static_cast<double>(res.stats.expandedNodes);
}
BENCHMARK(BM_AStarOpenCubePair)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 19, 1), {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
