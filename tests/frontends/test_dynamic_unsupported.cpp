// Moving obstacles and the front-ends that know no time (issue 17): every registered front-end
// either handles them or is refused with the named status `dynamic_unsupported` (never a
// silent static plan), and the ignore-motion baseline plans on frozen obstacles but is
// verified against the real motion.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <string>

#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/frozen_obstacles.h"
#include "pipeline/plan_pipeline.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan {
namespace {

ScenePtr crossingScene() {
  static const ScenePtr scene = std::make_shared<Scene>(generateScene("crossing", 1));
  return scene;
}

// openScene() with a gate that is far away at t = 0 and closes the whole cross-section at
// x = 3 from t = 0.5 s on: every trajectory from x < 3 to x > 3 meets it.
ScenePtr closingGateScene() {
  auto s = std::make_shared<Scene>(*test::openScene());
  DynamicObstacle gate;
  gate.name = "gate";
  gate.shape = DynamicObstacle::Shape::Box;
  gate.size = Eigen::Vector3d(0.4, 6.4, 2.4);
  gate.motion.kind = ObstacleMotion::Kind::Waypoints;
  gate.motion.times = {0.0, 0.5};
  gate.motion.points = {Eigen::Vector3d(3.0, -10.0, 1.0), Eigen::Vector3d(3.0, 0.0, 1.0)};
  s->dynamicObstacles.push_back(gate);
  return s;
}

PlanRunResult plan(const ScenePtr& scene, const std::string& frontEnd, bool ignoreMotion = false,
                   bool frontendOnly = false) {
  const PluginRegistry registry = makeBuiltinRegistry();
  PlanRunOptions options;
  options.frontendOnly = frontendOnly;
  options.frontendType = frontEnd;
  options.ignoreDynamicObstacles = ignoreMotion;
  QueryOverrides q;
  if (!scene->start) {
    q.start = Eigen::Vector3d(0.8, 0.0, 1.0);
    q.goal = Eigen::Vector3d(5.2, 0.0, 1.0);
  }
  return runPlanPipeline(scene, test::testRobot(), test::shippedPipeline("shape_adaptive.yaml"), registry, q,
                         options);
}

class DynamicSupport : public ::testing::TestWithParam<std::string> {};

TEST_P(DynamicSupport, EveryFrontEndHandlesMovingObstaclesOrSaysSo) {
  const PluginRegistry registry = makeBuiltinRegistry();
  const FrontEndPtr fe = registry.makeFrontEnd(GetParam(), Params());
  const PlanRunResult run = plan(crossingScene(), GetParam());
  if (fe->handlesMovingObstacles()) {
    EXPECT_NE(run.record.status, PlanStatus::DynamicUnsupported) << run.record.message;
    return;
  }
  EXPECT_EQ(run.record.status, PlanStatus::DynamicUnsupported) << toString(run.record.status);
  EXPECT_EQ(run.record.frontend.status, PlanStatus::DynamicUnsupported);
  EXPECT_NE(run.record.message.find("moving obstacles"), std::string::npos) << run.record.message;
  EXPECT_TRUE(run.record.trajectory.empty());
  EXPECT_EQ(exitCodeOf(run.record.status), 1);
  // The same front-end plans the scene's static part (the refusal is about the motion only).
  auto still = std::make_shared<Scene>(*crossingScene());
  still->dynamicObstacles.clear();
  EXPECT_NE(plan(still, GetParam(), false, true).record.status, PlanStatus::DynamicUnsupported);
}

INSTANTIATE_TEST_SUITE_P(Registered, DynamicSupport,
                         ::testing::ValuesIn(makeBuiltinRegistry().frontEndNames()));

TEST(MovingObstacleSupport, OmplFrontEndsCalledDirectlyRefuseMovingObstacles) {
  const PluginRegistry registry = makeBuiltinRegistry();
  const PlanningProblem problem =
      test::makeProblem(crossingScene(), test::shippedPipeline("shape_adaptive.yaml"));
  int ompl = 0;
  for (const std::string& name : registry.frontEndNames()) {
    if (name.rfind("ompl_", 0) != 0) continue;
    ++ompl;
    const FrontEndResult res = registry.makeFrontEnd(name, Params())->plan(problem);
    EXPECT_EQ(res.status, PlanStatus::DynamicUnsupported) << name;
    EXPECT_TRUE(res.waypoints.empty()) << name;
  }
  EXPECT_GE(ompl, 8);
}

TEST(MovingObstacleSupport, FreezingPutsTheObstaclesIntoTheStaticMap) {
  const ScenePtr scene = crossingScene();
  const ScenePtr frozen = freezeDynamicObstacles(scene, 2.0);
  EXPECT_TRUE(frozen->dynamicObstacles.empty());
  EXPECT_GT(frozen->occupiedLeafCount(), scene->occupiedLeafCount());
  for (const DynamicObstacle& o : scene->dynamicObstacles) {
    const Eigen::Vector3d c = o.centreAt(2.0);
    const octomap::OcTreeNode* n = frozen->octree->search(c.x(), c.y(), c.z());
    ASSERT_NE(n, nullptr) << o.name;
    EXPECT_TRUE(frozen->octree->isNodeOccupied(n)) << o.name;
  }
  const ScenePtr open = test::openScene();
  EXPECT_EQ(freezeDynamicObstacles(open, 0.0), open);
}

TEST(MovingObstacleSupport, TheIgnoreMotionBaselineIsVerifiedAgainstTheRealMotion) {
  // Frozen at t = 0 the gate is far outside the room: the baseline plans straight through
  // x = 3, and the verification against the moving gate refuses every such trajectory.
  const PlanRunResult baseline = plan(closingGateScene(), "kinodynamic_astar", true);
  EXPECT_EQ(baseline.record.frontend.status, PlanStatus::Success) << baseline.record.frontend.message;
  EXPECT_EQ(baseline.record.status, PlanStatus::VerificationFailed) << baseline.record.message;
  EXPECT_EQ(baseline.verification.failedCheck, "moving_obstacles") << baseline.verification.message;
  EXPECT_NE(baseline.verification.message.find("gate"), std::string::npos);
  // On the static part alone the same query verifies, so the failure is the motion's.
  auto still = std::make_shared<Scene>(*closingGateScene());
  still->dynamicObstacles.clear();
  EXPECT_EQ(plan(still, "kinodynamic_astar", true).record.status, PlanStatus::Success);
}

}  // namespace
}  // namespace morphplan
