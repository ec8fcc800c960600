// Front-end specific behaviour: parameters, statuses, determinism, fixed-size modes.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "plugins/frontends/kinodynamic_astar.h"
#include "plugins/frontends/radius_objective.h"
#include "tests/frontends/frontend_test_support.h"

namespace morphplan {
namespace {

FrontEndPtr make(const std::string& name, const std::string& yaml = "{}") {
  PluginRegistry reg = makeBuiltinRegistry();
  return reg.makeFrontEnd(name, Params(YAML::Load(yaml), "pipeline.yaml: frontend.params"));
}

TEST(FrontEndRegistry, RegistersTheKinodynamicOmplAndSstFrontEnds) {
  const auto names = makeBuiltinRegistry().frontEndNames();
  for (const char* n : {"kinodynamic_astar", "ompl_rrtconnect", "ompl_rrtstar", "ompl_informed_rrtstar",
                        "ompl_bitstar", "ompl_prmstar", "ompl_lazyprmstar", "ompl_fmt", "ompl_sst"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(OmplFrontEndParams, OmplKeysAreAcceptedAndUnknownKeysNamed) {
  EXPECT_NO_THROW(make("ompl_rrtconnect", "{range: 0.5}"));
  EXPECT_NO_THROW(make("ompl_rrtstar", "{range: 0.8, goal_bias: 0.1, radius_weight: 5}"));
  EXPECT_NO_THROW(make("ompl_sst", "{selection_radius: 0.3, pruning_radius: 0.1}"));
  try {
    make("ompl_rrtconnect", "{rnage: 0.5}");
    FAIL() << "no error for an unknown key";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rnage"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("range"), std::string::npos) << e.what();  // lists the valid ones
  }
  EXPECT_THROW(make("ompl_rrtstar", "{goal_bias: not_a_number}"), InputError);
  EXPECT_THROW(make("ompl_sst", "{bogus: 1}"), InputError);
}

TEST(FrontEndPipelines, EveryOmplAndReferencePipelineBuildsItsFrontEnd) {
  PluginRegistry reg = makeBuiltinRegistry();
  const std::string dir = std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/";
  for (const char* name :
       {"ompl_rrtconnect", "ompl_rrtstar", "ompl_informed_rrtstar", "ompl_bitstar", "ompl_prmstar",
        "ompl_lazyprmstar", "ompl_fmt", "ompl_sst", "frontend_astar_reference"}) {
    const PipelineConfig cfg = loadPipeline(dir + name + ".yaml");
    EXPECT_EQ(cfg.name, name);
    EXPECT_NO_THROW(
        reg.makeFrontEnd(cfg.frontend.type, Params(cfg.frontend.params, cfg.path + ": frontend.params")))
        << name;
    EXPECT_EQ(cfg.optimizer.type, "minco_shape_adaptive");
  }
}

TEST(KinodynamicAStarParams, UnknownAndInvalidKeysAreErrors) {
  EXPECT_NO_THROW(make("kinodynamic_astar", "{max_tau: 0.5, lambda_heu: 3, radius_weight: 5, check_num: 4}"));
  EXPECT_THROW(make("kinodynamic_astar", "{max_taux: 0.5}"), InputError);
  EXPECT_THROW(make("kinodynamic_astar", "{max_tau: -1}"), InputError);
  EXPECT_THROW(make("kinodynamic_astar", "{min_tau: 0.9, max_tau: 0.5}"), InputError);
}

TEST(RadiusObjective, SegmentCostByHand) {
  // 2 m at r = r_max / 2 throughout: 2 (1 + a 0.25).
  EXPECT_NEAR(RadiusRegularisedObjective::segmentCost(2.0, 0.1, 0.1, 4.0, 0.2), 2.0 * 2.0, 1e-12);
  EXPECT_NEAR(RadiusRegularisedObjective::segmentCost(2.0, 0.2, 0.2, 4.0, 0.2), 2.0, 1e-12);
  // Linear ramp r_max -> r_max / 2: mean of e^2 over the segment = (0 + 0 + 0.25) / 3.
  EXPECT_NEAR(RadiusRegularisedObjective::segmentCost(3.0, 0.2, 0.1, 6.0, 0.2),
              3.0 * (1.0 + 6.0 * 0.25 / 3.0), 1e-12);
}

bool sameWaypoints(const FrontEndResult& a, const FrontEndResult& b) {
  if (a.waypoints.size() != b.waypoints.size()) return false;
  for (std::size_t i = 0; i < a.waypoints.size(); ++i)
    if (a.waypoints[i].p != b.waypoints[i].p || a.waypoints[i].r != b.waypoints[i].r ||
        a.waypoints[i].t != b.waypoints[i].t)
      return false;
  return true;
}

TEST(OmplFrontEndSeeding, SameSeedSameOutputDifferentSeedDifferentOutput) {
  auto scene = test::wallScene();
  auto fe = make("ompl_rrtconnect");
  const auto pb1 = test::makeProblem(scene, {1, 0, 1}, {5, 0, 1}, RadiusMode::MaxSize, 1.0, 7);
  const FrontEndResult a = fe->plan(pb1);
  const FrontEndResult b = make("ompl_rrtconnect")->plan(pb1);  // a new instance, same process
  ASSERT_TRUE(a.success() && b.success());
  EXPECT_TRUE(sameWaypoints(a, b));
  const auto pb2 = test::makeProblem(scene, {1, 0, 1}, {5, 0, 1}, RadiusMode::MaxSize, 1.0, 8);
  const FrontEndResult c = fe->plan(pb2);
  ASSERT_TRUE(c.success());
  EXPECT_FALSE(sameWaypoints(a, c));
}

TEST(OmplFrontEndSeeding, AnytimePlannerIsReproducibleWithACheckBudget) {
  auto scene = test::wallScene();
  const auto pb = test::makeProblem(scene, {1, 0, 1}, {5, 0, 1}, RadiusMode::MaxSize, 10.0, 3);
  const FrontEndResult a = make("ompl_rrtstar", "{max_state_checks: 4000}")->plan(pb);
  const FrontEndResult b = make("ompl_rrtstar", "{max_state_checks: 4000}")->plan(pb);
  ASSERT_TRUE(a.success()) << a.message;
  ASSERT_TRUE(b.success()) << b.message;
  EXPECT_TRUE(sameWaypoints(a, b));
  EXPECT_LT(a.stats.wallTimeS, 5.0);
}

TEST(KinodynamicAStar, IsDeterministic) {
  auto scene = test::wallScene();
  const auto pb = test::makeProblem(scene, {1, 0, 1}, {5, 0, 1}, RadiusMode::Adaptive, 5.0);
  const FrontEndResult a = make("kinodynamic_astar")->plan(pb);
  const FrontEndResult b = make("kinodynamic_astar")->plan(pb);
  ASSERT_TRUE(a.success());
  EXPECT_TRUE(sameWaypoints(a, b));
  EXPECT_EQ(a.stats.expandedNodes, b.stats.expandedNodes);
  EXPECT_GT(a.stats.cost, 0.0);
}

TEST(KinodynamicAStar, OutOfNodesIsItsOwnStatus) {
  auto scene = test::sealedGoalScene();
  const auto pb = test::makeProblem(scene, {1, 0, 1}, {5, 0, 1}, RadiusMode::MaxSize, 10.0);
  const FrontEndResult res = make("kinodynamic_astar", "{max_nodes: 300}")->plan(pb);
  EXPECT_EQ(res.status, PlanStatus::OutOfNodes) << toString(res.status);
}

TEST(KinodynamicAStar, TimeoutIsItsOwnStatus) {
  auto scene = test::sealedGoalScene();
  const auto pb = test::makeProblem(scene, {1, 0, 1}, {5, 0, 1}, RadiusMode::Adaptive, 0.05);
  const FrontEndResult res = make("kinodynamic_astar", "{max_nodes: 10000000}")->plan(pb);
  EXPECT_EQ(res.status, PlanStatus::Timeout) << toString(res.status);
  EXPECT_LT(res.stats.wallTimeS, 0.2);
}

TEST(KinodynamicAStar, FixedModeHoldsTheGivenRadius) {
  auto scene = test::wallScene();
  PipelineConfig cfg;
  cfg.radiusMode = RadiusMode::Fixed;
  cfg.fixedRadius = 0.14;
  QueryOverrides o;
  o.start = Eigen::Vector3d(1, 0, 1);
  o.goal = Eigen::Vector3d(5, 0, 1);
  const auto pb = makePlanningProblem(scene, test::testRobot(), cfg, o);
  const FrontEndResult res = make("kinodynamic_astar")->plan(pb);
  ASSERT_TRUE(res.success()) << res.message;
  for (const auto& w : res.waypoints) {
    EXPECT_DOUBLE_EQ(w.r, 0.14);
    EXPECT_DOUBLE_EQ(w.vr, 0.0);
  }
  EXPECT_TRUE(test::verifyPath(pb, res.waypoints).collisionFree);
}

TEST(KinodynamicAStar, CarriesThePayloadThroughTheCollisionModel) {
  // The payload hangs 0.1 m below the body centre down to 0.3 m: a start 0.25 m above the
  // floor is free without it and in collision with it.
  auto scene = test::openScene();
  PipelineConfig cfg;
  cfg.usePayload = true;
  QueryOverrides o;
  o.start = Eigen::Vector3d(1, 0, 0.25);
  o.goal = Eigen::Vector3d(4, 0, 1.2);
  const auto withPayload = makePlanningProblem(scene, test::testRobot(), cfg, o);
  EXPECT_EQ(make("kinodynamic_astar")->plan(withPayload).status, PlanStatus::StartInCollision);
  cfg.usePayload = false;
  const auto without = makePlanningProblem(scene, test::testRobot(), cfg, o);
  EXPECT_TRUE(make("kinodynamic_astar")->plan(without).success());
  o.start = Eigen::Vector3d(1, 0, 1.0);
  cfg.usePayload = true;
  const auto ok = makePlanningProblem(scene, test::testRobot(), cfg, o);
  const FrontEndResult res = make("kinodynamic_astar")->plan(ok);
  ASSERT_TRUE(res.success());
  EXPECT_TRUE(test::verifyPath(ok, res.waypoints).collisionFree);
}

TEST(KinodynamicAStar, StartVelocityIsUsedAndLimitsHoldAfterTheShot) {
  // A fast start close to the goal: the unchecked OBVP shot would brake beyond a_max.
  auto scene = test::openScene();
  auto pb = test::makeProblem(scene, {1, 0, 1}, {1.6, 0, 1}, RadiusMode::MaxSize, 2.0);
  pb.startVelocity = Eigen::Vector3d(1.9, 0, 0);
  const FrontEndResult res = make("kinodynamic_astar")->plan(pb);
  ASSERT_TRUE(res.success()) << res.message;
  EXPECT_TRUE(res.waypoints.front().v.isApprox(Eigen::Vector3d(1.9, 0, 0)));
  const auto v = test::verifyPath(pb, res.waypoints);
  EXPECT_TRUE(v.withinLimits) << v.detail;
  EXPECT_TRUE(v.collisionFree) << v.detail;
}

TEST(KinodynamicAStar, PillarsFixedSizePathsAreFreeAndWithinLimits) {
  SceneGeneratorOptions opt;
  opt.length = 20.0;
  for (std::uint64_t seed : {1u, 2u}) {
    auto scene = std::make_shared<Scene>(generateScene("pillars", seed, opt));
    PipelineConfig cfg;
    cfg.radiusMode = RadiusMode::MaxSize;
    cfg.frontendTimeBudgetS = 5.0;
    const auto pb = makePlanningProblem(scene, test::testRobot(), cfg, {});
    const FrontEndResult res = make("kinodynamic_astar")->plan(pb);
    ASSERT_TRUE(res.success()) << "seed " << seed << ": " << toString(res.status) << " " << res.message;
    const auto v = test::verifyPath(pb, res.waypoints);
    EXPECT_TRUE(v.collisionFree) << v.detail;
    EXPECT_TRUE(v.withinLimits) << v.detail;
  }
}

}  // namespace
}  // namespace morphplan
