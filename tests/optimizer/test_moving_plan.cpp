// A whole plan (A* -> MINCO -> verification, the shipped shape_adaptive pipeline) through a
// crossing scene (issue 17): boxes cross a walled corridor at 0.5 m/s, timed to meet the straight
// run. The optimized trajectory is re-checked against the moving shapes at its own scene times
// by FCL (upright body cylinder against each primitive, every 5 ms); the same pipeline with the
// obstacles hidden from the planner flies into them, so the check has teeth.
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include <memory>

#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan {
namespace {

fcl::Transform3d at(const Eigen::Vector3d& c) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = c;
  return tf;
}

// First scene time at which the trajectory's upright body touches a moving box, or -1.
double firstMovingCollision(const PiecewiseTrajectory& traj, const std::vector<DynamicObstacle>& obs,
                            double h) {
  for (double t = 0.0; t <= traj.duration(); t += 0.005) {
    const Eigen::Vector4d x = traj.evaluate(t);
    const fcl::Cylinderd body(x[3], h);
    for (const DynamicObstacle& o : obs) {
      const fcl::Boxd box(o.size.x(), o.size.y(), o.size.z());
      fcl::CollisionRequestd req;
      fcl::CollisionResultd res;
      fcl::collide(&body, at(x.head<3>()), &box, at(o.centreAt(t)), req, res);
      if (res.isCollision()) return t;
    }
  }
  return -1.0;
}

std::shared_ptr<Scene> corridor() {
  auto scene = std::make_shared<Scene>(*test::sceneFromPrimitives(
      "crossing_corridor",
      {test::box({3.0, 0.9, 1.0}, {6.0, 0.2, 2.0}), test::box({3.0, -0.9, 1.0}, {6.0, 0.2, 2.0})},
      test::wallBounds(), 0.05));
  scene->start = EndpointState{Eigen::Vector3d(0.5, 0.0, 1.0), std::nullopt};
  scene->goal = EndpointState{Eigen::Vector3d(5.5, 0.0, 1.0), std::nullopt};
  return scene;
}

// First time the trajectory reaches x >= x0.
double timeAtX(const PiecewiseTrajectory& traj, double x0) {
  for (double t = 0.0; t <= traj.duration(); t += 0.005)
    if (traj.evaluate(t).x() >= x0) return t;
  return traj.duration();
}

TEST(MovingPlan, ShapeAdaptivePlanThreadsTheCrossers) {
  const PluginRegistry registry = makeBuiltinRegistry();
  const PipelineConfig pipeline = test::shippedPipeline("shape_adaptive.yaml");
  const double h = test::testRobot()->height();
  // The obstacle-blind plan first: two boxes then cross the corridor (0.5 m/s, opposite
  // directions) so that each is on the line when that plan passes x = 2 and x = 4.
  const PlanRunResult blind = runPlanPipeline(corridor(), test::testRobot(), pipeline, registry, {});
  ASSERT_TRUE(blind.success());
  const std::shared_ptr<Scene> scene = corridor();
  const double xs[] = {2.0, 4.0}, dirs[] = {1.0, -1.0};
  for (int k = 0; k < 2; ++k) {
    DynamicObstacle o;
    o.name = "crosser_" + std::to_string(k);
    o.shape = DynamicObstacle::Shape::Box;
    o.size = Eigen::Vector3d(0.4, 0.4, 2.4);
    o.motion.velocity = Eigen::Vector3d(0.0, 0.5 * dirs[k], 0.0);
    o.motion.start =
        Eigen::Vector3d(xs[k], 0.0, 1.0) - o.motion.velocity * timeAtX(blind.optimizer.trajectory, xs[k]);
    scene->dynamicObstacles.push_back(o);
  }
  ASSERT_GE(firstMovingCollision(blind.optimizer.trajectory, scene->dynamicObstacles, h), 0.0);
  // Known motion: the plan verifies and misses both at its own times.
  const PlanRunResult run = runPlanPipeline(scene, test::testRobot(), pipeline, registry, {});
  ASSERT_TRUE(run.success()) << toString(run.record.status);
  EXPECT_LT(firstMovingCollision(run.optimizer.trajectory, scene->dynamicObstacles, h), 0.0);
  // Same seed, same plan.
  const PlanRunResult again = runPlanPipeline(scene, test::testRobot(), pipeline, registry, {});
  ASSERT_TRUE(again.success());
  EXPECT_EQ(again.optimizer.trajectory.duration(), run.optimizer.trajectory.duration());
  EXPECT_EQ(again.optimizer.trajectory.evaluate(0.5 * run.optimizer.trajectory.duration()),
            run.optimizer.trajectory.evaluate(0.5 * run.optimizer.trajectory.duration()));
}

}  // namespace
}  // namespace morphplan
