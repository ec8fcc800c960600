// The retry's repair (pipeline/attempt_repair.h): a pin is the collision-free front-end point
// nearest the contact, the pinned warm start splits the path there, the pinned optimizer's
// trajectory passes through the pin exactly, and a retry after a collision runs pinned.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/scene_generator.h"
#include "pipeline/attempt_repair.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "plugins/optimizers/shape_adaptive_optimizer.h"
#include "plugins/optimizers/warm_start.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan {
namespace {

/** 0.5 m/s along y = 0, z = 1 from x = 0.5 to x = 5.5, a waypoint every 0.5 m, radius 0.2. */
FrontEndResult straightPath() {
  return test::straightFrontEndPath(10);
}

TEST(PinnedWarmStart, PinsBecomeWaypointsAtTheFrontEndTimeOfTheirPlace) {
  const std::vector<PathPin> pins{{Eigen::Vector3d(4.05, 0.3, 1.0), 0.15},
                                  {Eigen::Vector3d(1.6, -0.1, 1.2), 0.18}};
  WarmStartOptions options;
  options.pieceLength = 1.0;
  std::vector<int> pinned;
  const WarmStart ws = makePinnedWarmStart(straightPath(), options, pins, pinned);
  ASSERT_EQ(pinned.size(), 2u);
  // Ascending along the path: the pin at x = 1.6 first.
  const Eigen::Vector4d first = ws.waypoints.col(pinned[0]), second = ws.waypoints.col(pinned[1]);
  EXPECT_EQ(first, (Eigen::Vector4d() << pins[1].position, pins[1].radius).finished());
  EXPECT_EQ(second, (Eigen::Vector4d() << pins[0].position, pins[0].radius).finished());
  // Five 2 s pieces. x = 4.05 is t = 7.1 s, inside the piece [6, 8] s: split there. x = 1.6 is
  // t = 2.2 s, within a quarter piece of the waypoint at 2 s: that waypoint becomes the pin.
  EXPECT_EQ(ws.durations.size(), 6);
  EXPECT_NEAR(ws.durations.head(pinned[0] + 1).sum(), 2.0, 1e-12);
  EXPECT_NEAR(ws.durations.head(pinned[1] + 1).sum(), 7.1, 1e-12);
  EXPECT_NEAR(ws.durations.sum(), 10.0, 1e-12);
  EXPECT_GE(ws.durations.minCoeff(), 0.25 * 2.0);
  // Without pins it is the plain warm start.
  const WarmStart plain = makePinnedWarmStart(straightPath(), options, {}, pinned);
  EXPECT_TRUE(pinned.empty());
  EXPECT_EQ(plain.waypoints, makeWarmStart(straightPath(), options).waypoints);
  // Pins in the first or last quarter piece are dropped.
  makePinnedWarmStart(straightPath(), options, {{Eigen::Vector3d(0.6, 0.0, 1.0), 0.2}}, pinned);
  EXPECT_TRUE(pinned.empty());
}

TEST(PinnedOptimizer, TrajectoryPassesThroughThePinExactly) {
  const PipelineConfig cfg = test::shippedPipeline("shape_adaptive.yaml");
  PlanningProblem p = test::makeProblem(test::openScene(), Eigen::Vector3d(0.5, 0.0, 1.0),
                                        Eigen::Vector3d(5.5, 0.0, 1.0), RadiusMode::Adaptive, 1.0);
  const ShapeAdaptiveOptimizer base(
      ShapeAdaptiveOptions::fromParams(Params(cfg.optimizer.params, "optimizer")));
  // Off the straight line the optimizer would take on its own.
  const PathPin pin{Eigen::Vector3d(3.0, 0.4, 1.3), 0.16};
  const TrajectoryOptimizerPtr pinned = base.withPins({pin});
  ASSERT_NE(pinned, nullptr);
  const OptimizerResult free = ShapeAdaptiveOptimizer(base.options()).optimize(p, straightPath());
  const OptimizerResult held = pinned->optimize(p, straightPath());
  ASSERT_EQ(held.status, PlanStatus::Success) << held.message;
  ASSERT_EQ(free.status, PlanStatus::Success) << free.message;
  auto distanceToPin = [&](const PiecewiseTrajectory& traj) {
    double best = 1e9;
    for (const TrajectoryPiece& piece : traj.pieces())
      best = std::min(best, (piece.coefficients.row(0).head<3>().transpose() - pin.position).norm());
    return best;
  };
  // A piece of the pinned trajectory starts exactly at the pin (the guard may shrink the radius
  // by at most its overshoot, the position is untouched); the free one passes far from it.
  EXPECT_LT(distanceToPin(held.trajectory), 1e-12);
  EXPECT_GT(distanceToPin(free.trajectory), 0.2);
}

TEST(AttemptRepair, PinIsTheFreeFrontEndPointNearestTheContact) {
  const PipelineConfig cfg = test::shippedPipeline("shape_adaptive.yaml");
  const PlanningProblem p = test::makeProblem(test::wallScene(), Eigen::Vector3d(1.0, 0.0, 1.0),
                                              Eigen::Vector3d(5.0, 0.0, 1.0), RadiusMode::Adaptive, 1.0);
  FrontEndResult fe;
  fe.status = PlanStatus::Success;
  // Through the wall's gap at (3, 0, 1) at r_min.
  for (double x : {1.0, 2.0, 3.0, 4.0, 5.0}) {
    Waypoint w;
    w.p = Eigen::Vector3d(x, 0.0, 1.0);
    w.r = 0.131;
    fe.waypoints.push_back(w);
  }
  VerificationResult failure;
  failure.failedCheck = "collision";
  failure.position = Eigen::Vector3d(2.6, 0.25, 1.0);
  const std::optional<PathPin> pin = pinForCollision(p, fe, failure);
  ASSERT_TRUE(pin.has_value());
  EXPECT_LT((pin->position - Eigen::Vector3d(2.6, 0.0, 1.0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(pin->radius, 0.131);
  BodyPose pose;
  pose.position = pin->position;
  pose.radius = pin->radius;
  EXPECT_FALSE(p.collision.checker->inCollision(pose));
  // A contact beside the wall's solid part maps onto the path in the gap, still free.
  failure.position = Eigen::Vector3d(3.0, 0.6, 1.0);
  const std::optional<PathPin> inGap = pinForCollision(p, fe, failure);
  ASSERT_TRUE(inGap.has_value());
  pose.position = inGap->position;
  EXPECT_FALSE(p.collision.checker->inCollision(pose));
  // No repair for a failure that is no collision.
  failure.failedCheck = "max_vel";
  EXPECT_FALSE(pinForCollision(p, fe, failure).has_value());
  // Pins closer than the spacing are one pin.
  std::vector<PathPin> pins;
  EXPECT_TRUE(addPin(pins, *pin));
  EXPECT_FALSE(addPin(pins, PathPin{pin->position + Eigen::Vector3d(0.01, 0, 0), 0.131}));
  EXPECT_EQ(pins.size(), 1u);
}

// Regression (issue #13, "failed without repair"): Table I scene narrow_gaps seed 5645 (the
// bench's full size), max_size. The first attempt collides at t = 21.8 s; one retry with raised
// weights and a wider margin collides again at the same place, the pinned retry verifies.
TEST(AttemptRepair, RegressionNarrowGaps5645MaxSizeVerifiesAfterOnePinnedRetry) {
  const std::uint64_t seed = 5645;
  const ScenePtr scene = std::make_shared<Scene>(generateScene("narrow_gaps", seed));
  PipelineConfig cfg = test::shippedPipeline("max_size.yaml");
  cfg.retry.maxRetries = 1;
  // Budgets no loaded machine reaches: the runs end on their tolerances (deterministic).
  cfg.frontendTimeBudgetS = cfg.optimizerTimeBudgetS = cfg.totalTimeBudgetS = 60.0;
  const PlanningProblem p = test::makeProblem(scene, cfg, seed);
  const PluginRegistry registry = makeBuiltinRegistry();
  const PlanRunResult pinned = runPlanPipeline(p, cfg, registry);
  EXPECT_TRUE(pinned.success()) << pinned.record.message;
  EXPECT_EQ(pinned.record.attempts, 2);
  cfg.retry.pinOnCollision = false;
  const PlanRunResult unpinned = runPlanPipeline(p, cfg, registry);
  EXPECT_EQ(unpinned.record.status, PlanStatus::VerificationFailed);
  EXPECT_EQ(unpinned.verification.failedCheck, "collision") << unpinned.record.message;
}

}  // namespace
}  // namespace morphplan
