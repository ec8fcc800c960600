// The retry's model refinement (pipeline/attempt_repair.h, RetryPolicy::refineCapRings): an
// obstacle that pokes into a flat face of the cylinder between the side rings is invisible to
// the sampled body model, so the front-end path itself collides with the exact body and pins
// from it cannot repair the contact. The repair plans again with cap rings.
#include <gtest/gtest.h>

#include <optional>

#include "core/scene.h"
#include "pipeline/attempt_repair.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/files.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"
#include "tests/factory/trajectory_recheck.h"

namespace morphplan {
namespace {

/** A 0.1 m square post from the floor whose top (z = 0.98) pokes 3 cm into the bottom face of a
 *  body flying level at z = 1 over it; its sides stay 0.15 m from the side rings at r = 0.2. */
ScenePtr postScene() {
  Bounds b;
  b.min = Eigen::Vector3d(0.0, -1.0, 0.0);
  b.max = Eigen::Vector3d(4.0, 1.0, 2.0);
  return test::sceneFromPrimitives("post", {test::box({2.0, 0.0, 0.49}, {0.1, 0.1, 0.98})}, b, 0.02);
}

/** A straight front-end path at z = 1 over the post (tests/factory). */
FrontEndResult pathOverThePost() {
  return test::straightFrontEndPath(6);
}

TEST(BodyModelRepair, ContactInsideAFlatFaceIsFoundOnTheFrontEndPathAndSeenWithCapRings) {
  const PlanningProblem p = test::makeProblem(postScene(), Eigen::Vector3d(0.5, 0.0, 1.0),
                                              Eigen::Vector3d(3.5, 0.0, 1.0), RadiusMode::Adaptive, 1.0);
  const Eigen::Vector3d over(2.0, 0.0, 1.0);
  BodyPose pose;
  pose.position = over;
  pose.radius = 0.2;
  // The exact body touches the post; the side rings keep far more than the margin.
  ASSERT_TRUE(p.collision.checker->inCollision(pose));
  ASSERT_GT(p.collision.clearance->clearance(over, 0.2), p.safetyMargin + 0.05);
  // The front-end path's first exact contact is above the post.
  const std::optional<Eigen::Vector3d> contact = frontEndPathContact(p, pathOverThePost());
  ASSERT_TRUE(contact.has_value());
  EXPECT_NEAR(contact->x(), 2.0, 0.25);
  EXPECT_NEAR(contact->z(), 1.0, 1e-9);
  // Off the post the path is free, so the check is not just "some pose collides".
  FrontEndResult away = pathOverThePost();
  for (Waypoint& w : away.waypoints) w.p.y() = 0.6;
  EXPECT_FALSE(frontEndPathContact(p, away).has_value());
  // With cap rings the sampled model sees the post (the cap centre is inside it); same field.
  const PlanningProblem refined = withRefinedBodyModel(p, 2);
  EXPECT_EQ(refined.sampling.capRings, 2);
  EXPECT_EQ(refined.collision.field, p.collision.field);
  EXPECT_LT(refined.collision.clearance->clearance(over, 0.2), 0.0);
  EXPECT_GT(refined.collision.clearance->clearance(over + Eigen::Vector3d(0, 0.6, 0), 0.2), p.safetyMargin);
  // The poses follow the path within the step.
  const std::vector<BodyPose> poses = frontEndPathPoses(p, pathOverThePost(), 0.02);
  for (std::size_t i = 1; i < poses.size(); ++i)
    EXPECT_LE((poses[i].position - poses[i - 1].position).norm(), 0.02 + 1e-12);
}

// Regression (issue #13, `bench maps` on geb079, 100 pairs, seed 1): pair 16 in adaptive mode.
// The A* dives from the start past a table edge that enters the body's flat face; every attempt
// re-converged to a contact 0.23 m below the start (pins from that path could not help: it
// collides too). With the model refinement the second attempt verifies.
TEST(BodyModelRepair, RegressionGeb079Pair16VerifiesAfterTheRefinement) {
  const ScenePtr scene = loadScene(test::sourcePath("configs/scenes/geb079_demo.yaml"));
  PipelineConfig cfg = test::shippedPipeline("shape_adaptive.yaml");
  // Budgets no loaded machine reaches: the runs end on their tolerances (deterministic).
  cfg.frontendTimeBudgetS = cfg.optimizerTimeBudgetS = cfg.totalTimeBudgetS = 60.0;
  QueryOverrides o;
  o.start = Eigen::Vector3d(4.769155276, -6.274560449, 0.7700849426);
  o.goal = Eigen::Vector3d(3.015714438, 3.941287977, 0.958180378);
  o.seed = 17;
  const PlanningProblem p = makePlanningProblem(scene, test::testRobot(), cfg, o);
  const PluginRegistry registry = makeBuiltinRegistry();

  const PlanRunResult repaired = runPlanPipeline(p, cfg, registry);
  ASSERT_TRUE(repaired.success()) << repaired.record.message;
  EXPECT_EQ(repaired.record.attempts, 2);
  const test::RecheckResult recheck = test::recheckTrajectory(
      p, repaired.record.trajectory, *test::independentChecker(p), repaired.record.yaw);
  EXPECT_TRUE(recheck.passed) << recheck.failure;
  // The path the plan came from is free for the exact body; the first one was not.
  EXPECT_FALSE(frontEndPathContact(p, repaired.record.frontend).has_value());

  // Without the refinement the front-end path collides: pins from it cannot be the repair. (That
  // run used to end `verification_failed`; since the bounds keep the safety margin, issue 13, its
  // stiffer retry verifies as well, so only the path's contact is asserted here.)
  cfg.retry.refineCapRings = 0;
  const PlanRunResult unrepaired = runPlanPipeline(p, cfg, registry);
  EXPECT_TRUE(frontEndPathContact(p, unrepaired.record.frontend).has_value());
}

}  // namespace
}  // namespace morphplan
