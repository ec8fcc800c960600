// The reachability pre-check in the plan pipeline: every registered front-end answers an
// enclosed-room query `unreachable` (naming the enclosed side) without searching, and a fixed
// large radius that only shrinking would get through is `unreachable` with the shrinking message.
#include <gtest/gtest.h>

#include <string>

#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "pipeline/reachability_precheck.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan {
namespace {

std::vector<std::string> frontEndNames() {
  return makeBuiltinRegistry().frontEndNames();
}

PlanRunResult plan(const ScenePtr& scene, const std::string& pipelineFile, const std::string& frontEnd,
                   bool frontendOnly = false) {
  const PluginRegistry registry = makeBuiltinRegistry();
  PlanRunOptions options;
  options.frontendType = frontEnd;
  options.frontendOnly = frontendOnly;
  return runPlanPipeline(scene, test::testRobot(), test::shippedPipeline(pipelineFile), registry, {},
                         options);
}

class ReachabilityPipeline : public ::testing::TestWithParam<std::string> {};

TEST_P(ReachabilityPipeline, EnclosedGoalOrStartIsUnreachable) {
  for (bool goalInside : {true, false}) {
    for (bool frontendOnly : {false, true}) {
      const PlanRunResult run =
          plan(test::enclosedRoomScene(goalInside), "shape_adaptive.yaml", GetParam(), frontendOnly);
      const PlanRecord& rec = run.record;
      ASSERT_EQ(rec.status, PlanStatus::Unreachable) << toString(rec.status) << ": " << rec.message;
      const std::string side = goalInside ? "the goal (5.00, 0.00, 1.00)" : "the start (5.00, 0.00, 1.00)";
      EXPECT_NE(rec.message.find(side), std::string::npos) << rec.message;
      EXPECT_NE(rec.message.find("enclosed"), std::string::npos) << rec.message;
      // No search ran: no waypoints, no expansions, no optimizer attempt.
      EXPECT_EQ(rec.frontend.status, PlanStatus::Unreachable);
      EXPECT_EQ(rec.frontend.frontend, GetParam());
      EXPECT_TRUE(rec.frontend.waypoints.empty());
      EXPECT_EQ(rec.frontend.stats.expandedNodes, 0u);
      EXPECT_EQ(rec.attempts, 0);
      ASSERT_EQ(rec.metrics.count("reachability_time_s"), 1u);
      EXPECT_GT(rec.metrics.at("reachability_time_s"), 0.0);
      EXPECT_EQ(exitCodeOf(rec.status), 1);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, ReachabilityPipeline, ::testing::ValuesIn(frontEndNames()));

TEST(ReachabilityPrecheck, MaxSizeThroughTheShaftNeedsShrinking) {
  const ScenePtr scene = test::shaftScene();
  const PlanRunResult run = plan(scene, "max_size.yaml", "kinodynamic_astar");
  ASSERT_EQ(run.record.status, PlanStatus::Unreachable) << run.record.message;
  EXPECT_NE(run.record.message.find("the goal is reachable only by shrinking (use the adaptive mode)"),
            std::string::npos)
      << run.record.message;
  EXPECT_NE(run.record.message.find("max_size radius 0.211 m"), std::string::npos) << run.record.message;
  // The adaptive mode may shrink: not unreachable.
  const PlanningProblem adaptive = test::makeProblem(scene, test::shippedPipeline("shape_adaptive.yaml"));
  const ReachabilityPrecheck check = runReachabilityPrecheck(adaptive, 1e-3);
  EXPECT_TRUE(check.reachable) << check.message;
  EXPECT_GT(check.wallTimeS, 0.0);
  // Neither is min_size.
  const PlanningProblem small = test::makeProblem(scene, test::shippedPipeline("min_size.yaml"));
  EXPECT_TRUE(runReachabilityPrecheck(small, 1e-3).reachable);
}

TEST(ReachabilityPrecheck, ShippedPresetQueriesAreReachable) {
  for (const char* preset : {"narrow_gaps", "pillars"})
    for (const char* pipeline : {"shape_adaptive.yaml", "max_size.yaml"}) {
      const PlanningProblem pb =
          test::makeProblem(test::presetScene(preset), test::shippedPipeline(pipeline));
      const ReachabilityPrecheck check = runReachabilityPrecheck(pb, 1e-3);
      EXPECT_TRUE(check.reachable) << preset << " " << pipeline << ": " << check.message;
    }
}

}  // namespace
}  // namespace morphplan
