// `bench dynamic`: the independent re-check against FCL poses of its own, the shape of the
// tables (every speed x variant, the baseline, the pointer to the sensed flights), determinism of the
// outcomes, shards that merge into the unsharded runs, and bad options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bench/bench_merge.h"
#include "bench/dynamic_bench.h"
#include "core/errors.h"
#include "core/robot_model.h"
#include "pipeline/planning_query.h"
#include "tests/factory/files.h"

namespace morphplan {
namespace {

// A 6 x 2 x 2 m room, start (1, 1, 1.2) and goal (5, 1, 1.2); a sphere crossing the line at
// x = 3 at scene time tCross (the straight 8 s quintic is at x = 3 at t = 4 s).
PlanningProblem room(double tCross) {
  auto s = std::make_shared<Scene>();
  s->name = "room";
  s->resolution = 0.05;
  s->bounds.max = Eigen::Vector3d(6.0, 2.0, 2.0);
  Primitive box;
  box.centre = Eigen::Vector3d(0.3, 0.3, 0.3);
  box.size = Eigen::Vector3d(0.2, 0.2, 0.2);
  s->primitives.push_back(box);
  s->octree = rasterisePrimitives(s->primitives, s->bounds, s->resolution);
  s->start = EndpointState{Eigen::Vector3d(1.0, 1.0, 1.2), 0.17};
  s->goal = EndpointState{Eigen::Vector3d(5.0, 1.0, 1.2), 0.17};
  DynamicObstacle o;
  o.name = "crosser";
  o.radius = 0.2;
  o.motion.start = Eigen::Vector3d(3.0, 1.0 - tCross, 1.2);
  o.motion.velocity = Eigen::Vector3d(0.0, 1.0, 0.0);
  s->dynamicObstacles.push_back(o);
  PipelineConfig cfg;
  return makePlanningProblem(s, RobotModel::loadDefault(), cfg);
}

PiecewiseTrajectory straight(const PlanningProblem& p, double T) {
  TrajectoryPiece piece;
  piece.duration = T;
  Eigen::Vector4d from, to;
  from << p.startPosition, 0.17;
  to << p.goalPosition, 0.17;
  const Eigen::Vector4d d = to - from;
  piece.coefficients.row(0) = from.transpose();
  piece.coefficients.row(3) = 10.0 * d.transpose() / std::pow(T, 3);
  piece.coefficients.row(4) = -15.0 * d.transpose() / std::pow(T, 4);
  piece.coefficients.row(5) = 6.0 * d.transpose() / std::pow(T, 5);
  return PiecewiseTrajectory({piece});
}

TEST(DynamicBench, TheRecheckSeesTheMovingShapesAtSceneTime) {
  EXPECT_TRUE(recheckCollides(room(4.0), straight(room(4.0), 8.0), 1e-3));
  EXPECT_FALSE(recheckCollides(room(7.0), straight(room(7.0), 8.0), 1e-3));  // behind the robot
  PlanningProblem shifted = room(14.0);
  EXPECT_FALSE(recheckCollides(shifted, straight(shifted, 8.0), 1e-3));
  shifted.startTimeS = 10.0;
  EXPECT_TRUE(recheckCollides(shifted, straight(shifted, 8.0), 1e-3));
}

DynamicBenchOptions small() {
  DynamicBenchOptions o;
  o.runs = 1;
  o.seed = 3;
  o.speeds = {0.0, 1.0};
  o.pipelines = {"shape_adaptive"};
  return o;
}

TEST(DynamicBench, EverySpeedAndVariantHasARowAndTheBaselineRuns) {
  const DynamicBenchOptions o = small();
  const DynamicRuns runs = runDynamicBench(o);
  ASSERT_EQ(runs.variants.size(), 2u);
  EXPECT_EQ(runs.variants[1], runs.variants[0] + "+ignore_motion");
  ASSERT_EQ(runs.scenes.size(), 2u);
  EXPECT_EQ(runs.scenes[1].speedMps, 1.0);
  EXPECT_EQ(runs.scenes[0].seed, runs.scenes[1].seed);  // the same scene at every speed
  for (const DynamicSceneRun& s : runs.scenes) {
    const DynamicVariantRun& baseline = s.variants[1];
    EXPECT_NE(baseline.status, "dynamic_unsupported");  // the frozen scene is static
    // A verified success never collides in the re-check.
    for (const DynamicVariantRun& v : s.variants)
      if (v.success) {
        EXPECT_FALSE(v.trueCollision) << v.status;
      }
    // A baseline trajectory the re-check finds colliding was refused by the verifier.
    if (baseline.trueCollision) {
      EXPECT_FALSE(baseline.success);
    }
  }
  const std::vector<DynamicRow> rows = dynamicRows(runs);
  ASSERT_EQ(rows.size(), 4u);
  const std::string md = dynamicMarkdown(rows, o);
  EXPECT_NE(md.find("Sensed motion: flights, `--sensed`"), std::string::npos) << md;
  // Same options, same outcomes.
  const DynamicRuns again = runDynamicBench(o);
  for (std::size_t k = 0; k < runs.scenes.size(); ++k)
    for (std::size_t i = 0; i < runs.variants.size(); ++i) {
      EXPECT_EQ(again.scenes[k].variants[i].status, runs.scenes[k].variants[i].status);
      EXPECT_EQ(again.scenes[k].variants[i].timeToGoalS, runs.scenes[k].variants[i].timeToGoalS);
    }
  // The shards merge back into the same runs.
  std::vector<std::string> dirs;
  for (int i = 1; i <= 2; ++i) {
    DynamicBenchOptions part = o;
    part.shard = Shard{i, 2};
    dirs.push_back(test::scratchDir("dynamic_shard_" + std::to_string(i)));
    test::writeBytes(dirs.back() + "/" + kShardFileName,
                     shardFileText(dynamicShardFile(part, runDynamicBench(part))));
  }
  const std::vector<BenchFile> merged = mergeBenchOutputs(dirs);
  std::string runsCsv;
  for (const BenchFile& f : merged)
    if (f.name == "dynamic_runs.csv") runsCsv = f.content;
  // Header plus 2 scenes x 2 variants, with the statuses of the unsharded run.
  EXPECT_EQ(std::count(runsCsv.begin(), runsCsv.end(), '\n'), 1 + 2 * 2);
  for (const DynamicSceneRun& s : runs.scenes)
    for (const DynamicVariantRun& v : s.variants)
      EXPECT_NE(runsCsv.find("," + v.status + ","), std::string::npos);
}

TEST(DynamicBench, BadOptionsAreInputErrors) {
  DynamicBenchOptions o = small();
  o.speeds = {-1.0};
  EXPECT_THROW(runDynamicBench(o), InputError);
  o = small();
  o.runs = 0;
  EXPECT_THROW(runDynamicBench(o), InputError);
  o = small();
  o.pipelines = {"no_such_pipeline"};
  EXPECT_THROW(runDynamicBench(o), InputError);
}

}  // namespace
}  // namespace morphplan
