// The exact verification stage catches collisions and limit violations, and the pipeline's
// results pass an independent dense FCL re-check; post-grasp planning with the payload.
#include <gtest/gtest.h>

#include <memory>

#include "core/flatness.h"
#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"
#include "tests/factory/trajectory_recheck.h"

namespace morphplan {
namespace {

ScenePtr slotRoomScene();

PlanningProblem problemFor(ScenePtr scene, const PipelineConfig& cfg) {
  return makePlanningProblem(scene, test::testRobot(), cfg);
}

// A single rest-to-rest quintic from start to goal in `duration` s at constant radius.
PiecewiseTrajectory straightQuintic(const PlanningProblem& p, double duration, double r) {
  TrajectoryPiece piece;
  piece.duration = duration;
  const Eigen::Vector3d d = p.goalPosition - p.startPosition;
  const double T = duration;
  // s(t) = 10 u^3 - 15 u^4 + 6 u^5, u = t / T.
  piece.coefficients.row(0) << p.startPosition.transpose(), r;
  piece.coefficients.row(3) << 10.0 * d.transpose() / std::pow(T, 3), 0.0;
  piece.coefficients.row(4) << -15.0 * d.transpose() / std::pow(T, 4), 0.0;
  piece.coefficients.row(5) << 6.0 * d.transpose() / std::pow(T, 5), 0.0;
  return PiecewiseTrajectory({piece});
}

TEST(Verification, CatchesACollidingTrajectory) {
  PipelineConfig cfg;
  cfg.path = "test";
  const PlanningProblem p = problemFor(test::presetScene("narrow_gaps"), cfg);
  const PiecewiseTrajectory traj = straightQuintic(p, 30.0, 0.211);
  const VerificationResult v = verifyTrajectory(p, traj);
  ASSERT_FALSE(v.passed);
  EXPECT_EQ(v.failedCheck, "collision");
  // The reported pose really is in collision, and it lies on the trajectory at the reported time.
  BodyPose pose;
  pose.position = v.position;
  pose.radius = 0.211;
  pose.rotation = attitudeFromAcceleration(traj.evaluate(v.time, 2).head<3>(), 0.0);
  EXPECT_TRUE(p.collision.checker->inCollision(pose));
  EXPECT_LT((traj.evaluate(v.time).head<3>() - v.position).norm(), 1e-9);
  EXPECT_NE(v.message.find("t = "), std::string::npos);
}

TEST(Verification, CatchesASpeedViolation) {
  PipelineConfig cfg;
  cfg.path = "test";
  const PlanningProblem p = problemFor(test::presetScene("narrow_gaps"), cfg);
  // 16 m in 4 s peaks at 1.875 * 4 m/s: far above v_max = 2 m/s, long before any wall.
  const VerificationResult v = verifyTrajectory(p, straightQuintic(p, 4.0, 0.211));
  ASSERT_FALSE(v.passed);
  EXPECT_TRUE(v.failedCheck == "max_vel" || v.failedCheck == "max_acc") << v.failedCheck;
}

TEST(Verification, CatchesARadiusOutsideTheMode) {
  PipelineConfig cfg;
  cfg.path = "test";
  cfg.radiusMode = RadiusMode::MinSize;
  const PlanningProblem p = problemFor(test::presetScene("narrow_gaps"), cfg);
  const VerificationResult v = verifyTrajectory(p, straightQuintic(p, 30.0, 0.2));
  ASSERT_FALSE(v.passed);
  EXPECT_EQ(v.failedCheck, "radius_range");
}

// The grouped (inflated-window) collision check against one FCL query per pose: the same
// verdict, the same first failing pose, on colliding and on free trajectories, with and
// without payload; and fewer FCL queries on a free one.
// Compared at the poses only (sweepTolerance 0), where the grouping must not change a thing; the
// swept check (the default) must never pass what the poses-only check fails.
void expectSameVerdict(const PlanningProblem& p, const PiecewiseTrajectory& traj, const std::string& what) {
  VerificationOptions grouped;
  grouped.sweepTolerance = 0.0;
  VerificationOptions single = grouped;
  single.windowInflations.clear();
  const VerificationResult swept = verifyTrajectory(p, traj);
  const VerificationResult a = verifyTrajectory(p, traj, grouped);
  const VerificationResult b = verifyTrajectory(p, traj, single);
  if (swept.passed) {
    EXPECT_TRUE(a.passed) << what << ": the swept check passed what the poses fail";
  }
  if (!a.passed) {
    EXPECT_EQ(swept.failedCheck, a.failedCheck) << what << ": " << swept.message;
  }
  EXPECT_EQ(a.passed, b.passed) << what << ": " << a.message << " vs " << b.message;
  EXPECT_EQ(a.failedCheck, b.failedCheck) << what;
  EXPECT_EQ(a.time, b.time) << what;
  EXPECT_EQ(a.message, b.message) << what;
  EXPECT_EQ(a.posesChecked, b.posesChecked) << what;
  EXPECT_EQ(b.fclQueries, b.posesChecked) << what;
}

TEST(Verification, GroupedCollisionCheckGivesTheSingleQueryVerdict) {
  PipelineConfig cfg = test::shippedPipeline("shape_adaptive.yaml");
  const PlanningProblem p = problemFor(test::presetScene("narrow_gaps"), cfg);
  // Straight lines through the walls at several radii and speeds: colliding.
  for (double r : {0.131, 0.17, 0.211})
    for (double T : {20.0, 30.0}) expectSameVerdict(p, straightQuintic(p, T, r), "straight");
  // A verified plan, then the same plan shifted sideways by a few centimetres: free or grazing.
  PluginRegistry registry = makeBuiltinRegistry();
  PlanRunOptions options;
  options.frontendType = "ompl_rrtconnect";
  const PlanRunResult run = runPlanPipeline(p, cfg, registry, options);
  ASSERT_TRUE(run.success()) << run.record.message;
  VerificationOptions posesOnly;
  posesOnly.sweepTolerance = 0.0;
  const VerificationResult free = verifyTrajectory(p, run.record.trajectory, posesOnly);
  ASSERT_TRUE(free.passed);
  EXPECT_LT(free.fclQueries, free.posesChecked / 2) << "the grouping saves nothing";
  expectSameVerdict(p, run.record.trajectory, "plan");
  int collided = 0;
  for (double dy : {-0.12, -0.08, -0.04, 0.02, 0.04, 0.08, 0.12}) {
    std::vector<TrajectoryPiece> pieces = run.record.trajectory.pieces();
    for (TrajectoryPiece& piece : pieces) piece.coefficients(0, 1) += dy;
    const PiecewiseTrajectory shifted(std::move(pieces));
    expectSameVerdict(p, shifted, "shifted by " + std::to_string(dy));
    if (!verifyTrajectory(p, shifted).passed) ++collided;
  }
  EXPECT_GT(collided, 0) << "no shifted plan collided: the comparison would not cover a failure";
}

TEST(Verification, GroupedCollisionCheckWithPayload) {
  const ScenePtr scene = slotRoomScene();
  const PipelineConfig cfg = test::shippedPipeline("grasp_transport.yaml");
  const PlanningProblem withPayload = problemFor(scene, cfg);
  ASSERT_TRUE(withPayload.payload.has_value());
  // Straight through the slot at several heights: the ring fits, the hanging box does not.
  int payloadHits = 0;
  for (double dz : {-0.1, 0.0, 0.05, 0.1, 0.3}) {
    PiecewiseTrajectory traj = straightQuintic(withPayload, 12.0, cfg.fixedRadius);
    std::vector<TrajectoryPiece> pieces = traj.pieces();
    for (TrajectoryPiece& piece : pieces) piece.coefficients(0, 2) += dz;
    const PiecewiseTrajectory shifted(std::move(pieces));
    expectSameVerdict(withPayload, shifted, "dz " + std::to_string(dz));
    const VerificationResult v = verifyTrajectory(withPayload, shifted);
    if (v.failedCheck == "payload_collision") ++payloadHits;
  }
  EXPECT_GT(payloadHits, 0) << "no payload collision: the comparison would not cover one";
}

// Dense independent re-check of a returned plan (tests/factory/trajectory_recheck.h).
void recheck(const PlanningProblem& p, const PiecewiseTrajectory& traj) {
  const test::RecheckResult r = test::recheckTrajectory(p, traj);
  EXPECT_TRUE(r.passed) << r.failure;
}

TEST(PlanPipeline, AdaptivePlanOnNarrowGapsVerifies) {
  const PipelineConfig cfg = test::shippedPipeline("shape_adaptive.yaml");
  const PlanningProblem p = problemFor(test::presetScene("narrow_gaps"), cfg);
  PluginRegistry registry = makeBuiltinRegistry();
  PlanRunOptions options;
  options.frontendType = "ompl_rrtconnect";
  const PlanRunResult run = runPlanPipeline(p, cfg, registry, options);
  ASSERT_TRUE(run.success()) << run.record.message;
  recheck(p, run.record.trajectory);
  for (const char* key :
       {"pce", "rce", "sorr", "time_cost", "total_cost", "energy_kj", "duration_s", "min_clearance_m",
        "max_speed", "max_acc", "frontend_time_s", "optimizer_time_s", "verify_time_s"})
    EXPECT_TRUE(run.record.metrics.count(key)) << key;
  const auto& m = run.record.metrics;
  EXPECT_NEAR(m.at("total_cost"), m.at("pce") + m.at("rce") + m.at("sorr") + m.at("time_cost"), 1e-9);
  EXPECT_GT(m.at("energy_kj"), 0.0);
}

TEST(PlanPipeline, MaxSizeHoldsTheRadius) {
  const PipelineConfig cfg = test::shippedPipeline("max_size.yaml");
  const PlanningProblem p = problemFor(test::presetScene("narrow_gaps"), cfg);
  PluginRegistry registry = makeBuiltinRegistry();
  PlanRunOptions options;
  options.frontendType = "ompl_rrtconnect";
  const PlanRunResult run = runPlanPipeline(p, cfg, registry, options);
  if (!run.success()) GTEST_SKIP() << "no max-size path through this scene: " << run.record.message;
  for (double t = 0.0; t <= run.record.trajectory.duration(); t += 0.05)
    ASSERT_NEAR(run.record.trajectory.evaluate(t)(3), 0.211, 1e-9);
  EXPECT_NEAR(run.record.metrics.at("rce"), 0.0, 1e-12);
  EXPECT_NEAR(run.record.metrics.at("sorr"), 0.0, 1e-12);
}

TEST(GraspTransport, PostGraspPlanWithPayloadVerifies) {
  const ScenePtr scene = std::make_shared<Scene>(generateScene("grasp_transport", 1));
  PipelineConfig cfg = test::shippedPipeline("grasp_transport.yaml");
  // Budgets no loaded machine reaches: the test is about the payload, not the clock
  // (regression: under load the 3 s total ran out in the 0.02 m field build).
  cfg.frontendTimeBudgetS = cfg.optimizerTimeBudgetS = 60.0;
  cfg.totalTimeBudgetS = 180.0;
  ASSERT_TRUE(cfg.usePayload);
  ASSERT_EQ(cfg.radiusMode, RadiusMode::Fixed);
  PluginRegistry registry = makeBuiltinRegistry();
  const PlanningProblem withPayload = problemFor(scene, cfg);
  ASSERT_TRUE(withPayload.payload.has_value());
  const PlanRunResult run = runPlanPipeline(withPayload, cfg, registry);
  ASSERT_TRUE(run.success()) << run.record.message;
  recheck(withPayload, run.record.trajectory);
  for (double t = 0.0; t <= run.record.trajectory.duration(); t += 0.05)
    ASSERT_NEAR(run.record.trajectory.evaluate(t)(3), cfg.fixedRadius, 1e-9);
}

// A room split by a wall whose only opening is a slot for the ring alone (h + 0.10 m high).
ScenePtr slotRoom() {
  return slotRoomScene();
}
ScenePtr slotRoomScene() {
  auto scene = std::make_shared<Scene>();
  scene->name = "slot_room";
  scene->resolution = 0.02;
  scene->bounds.min = Eigen::Vector3d(0.0, 0.0, 0.0);
  scene->bounds.max = Eigen::Vector3d(4.0, 2.0, 2.0);
  Primitive wall;
  wall.kind = Primitive::Kind::Wall;
  wall.centre = Eigen::Vector3d(2.0, 1.0, 1.0);
  wall.size = Eigen::Vector3d(0.1, 2.0, 2.0);
  Primitive::Gap slot;
  slot.centre = Eigen::Vector3d(2.0, 1.0, 1.2);
  slot.width = 0.5;
  slot.height = 0.2;
  wall.gaps.push_back(slot);
  scene->primitives.push_back(wall);
  scene->octree = rasterisePrimitives(scene->primitives, scene->bounds, scene->resolution);
  scene->start = EndpointState{Eigen::Vector3d(0.8, 1.0, 1.2), 0.15};
  scene->goal = EndpointState{Eigen::Vector3d(3.2, 1.0, 1.2), 0.15};
  return scene;
}

TEST(GraspTransport, PlanWithoutPayloadInTheModelCollidesWhenCheckedWithIt) {
  const ScenePtr scene = slotRoom();
  PipelineConfig cfg = test::shippedPipeline("grasp_transport.yaml");
  PluginRegistry registry = makeBuiltinRegistry();
  PipelineConfig bare = cfg;
  bare.usePayload = false;
  const PlanningProblem noPayload = problemFor(scene, bare);
  const PlanRunResult bareRun = runPlanPipeline(noPayload, bare, registry);
  ASSERT_TRUE(bareRun.success()) << bareRun.record.message;
  // The ring fits through the slot; the box hanging below it does not.
  const PlanningProblem withPayload = problemFor(scene, cfg);
  const VerificationResult v = verifyTrajectory(withPayload, bareRun.record.trajectory);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.failedCheck, "payload_collision") << v.message;
  // And planning with the payload never returns an unverified trajectory.
  const PlanRunResult loaded = runPlanPipeline(withPayload, cfg, registry);
  EXPECT_FALSE(loaded.success());
}

}  // namespace
}  // namespace morphplan
