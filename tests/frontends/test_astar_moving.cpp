// The kinodynamic A* in space-time (issue 17): one obstacle crossing or sitting on the straight
// line forces a wait, a detour or a shrink, each case built to demand it (the plan that ignores
// the obstacle hits it); every path is re-checked against the moving shape at its own times with
// FCL (fcl::collide of the body cylinder with the primitive at that time, every 5 ms).
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "frontend_test_support.h"
#include "plugins/frontends/kinodynamic_astar.h"

namespace morphplan::test {
namespace {

constexpr double kRMin = 0.131;

std::unique_ptr<fcl::CollisionGeometryd> fclShape(const DynamicObstacle& o) {
  switch (o.shape) {
    case DynamicObstacle::Shape::Box: return std::make_unique<fcl::Boxd>(o.size.x(), o.size.y(), o.size.z());
    case DynamicObstacle::Shape::Cylinder: return std::make_unique<fcl::Cylinderd>(o.radius, o.height);
    case DynamicObstacle::Shape::Sphere: return std::make_unique<fcl::Sphered>(o.radius);
  }
  return nullptr;
}

fcl::Transform3d at(const Eigen::Vector3d& c) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = c;
  return tf;
}

// Scene time of the first pose of `wps` (flown from startTimeS) that touches one of the
// obstacles, or -1 when none does.
double firstMovingCollision(const std::vector<DynamicObstacle>& obstacles, double height, double startTimeS,
                            const std::vector<Waypoint>& wps) {
  for (std::size_t i = 0; i + 1 < wps.size(); ++i) {
    const double T = wps[i + 1].t - wps[i].t;
    const int steps = std::max(1, static_cast<int>(std::ceil(T / 0.005)));
    for (int k = 0; k <= steps; ++k) {
      const double s = static_cast<double>(k) / steps, t = startTimeS + wps[i].t + s * T;
      const PathSample ps = samplePath(wps[i], wps[i + 1], s);
      const fcl::Cylinderd body(ps.x[3], height);
      for (const DynamicObstacle& o : obstacles) {
        const auto shape = fclShape(o);
        fcl::CollisionRequestd req;
        fcl::CollisionResultd res;
        fcl::collide(&body, at(ps.x.head<3>()), shape.get(), at(o.centreAt(t)), req, res);
        if (res.isCollision()) return t;
      }
    }
  }
  return -1.0;
}

DynamicObstacle movingBox(const Eigen::Vector3d& size, const Eigen::Vector3d& start,
                          const Eigen::Vector3d& vel) {
  DynamicObstacle o;
  o.name = "mover";
  o.shape = DynamicObstacle::Shape::Box;
  o.size = size;
  o.motion.start = start;
  o.motion.velocity = vel;
  return o;
}

struct Outcome {
  FrontEndResult result;
  PlanningProblem problem;
};

// Plans on `scene` with the obstacles known (or, `ignore`, without them).
Outcome plan(const ScenePtr& base, const std::vector<DynamicObstacle>& obstacles,
             const Eigen::Vector3d& start, const Eigen::Vector3d& goal, RadiusMode mode, bool ignore = false,
             double startTimeS = 0.0, double budgetS = 20.0) {
  auto scene = std::make_shared<Scene>(*base);
  if (!ignore) scene->dynamicObstacles = obstacles;
  Outcome out{FrontEndResult{}, makeProblem(scene, start, goal, mode, budgetS)};
  out.problem.startTimeS = startTimeS;
  KinodynamicAStar astar{KinodynamicAStarConfig{}};
  out.result = astar.plan(out.problem);
  return out;
}

// Checks the known-motion plan and that the one ignoring the obstacle hits it.
void expectDemandedAndFree(const Outcome& known, const Outcome& ignorant,
                           const std::vector<DynamicObstacle>& obs) {
  ASSERT_EQ(known.result.status, PlanStatus::Success) << known.result.message;
  const double h = known.problem.collision.clearance->shape().height, t0 = known.problem.startTimeS;
  const Verification v = verifyPath(known.problem, known.result.waypoints);
  EXPECT_TRUE(v.collisionFree) << v.detail;
  EXPECT_LT(firstMovingCollision(obs, h, t0, known.result.waypoints), 0.0);
  ASSERT_EQ(ignorant.result.status, PlanStatus::Success) << ignorant.result.message;
  EXPECT_GE(firstMovingCollision(obs, h, t0, ignorant.result.waypoints), 0.0)
      << "the case does not demand anything: the obstacle-blind path misses it";
}

ScenePtr corridorScene() {
  // A 1.2 m wide corridor along x, walls full height.
  return sceneFromPrimitives("corridor",
                             {box({3.0, 0.7, 1.0}, {6.0, 0.2, 2.0}), box({3.0, -0.7, 1.0}, {6.0, 0.2, 2.0})},
                             wallBounds(), 0.05);
}

// A box wider than the corridor (1.4 m) crosses it at 0.3 m/s: it closes the corridor to r_min
// from t ~ 0.5 s to t ~ 3.5 s, before the robot can get past x = 3.5; no way round it.
TEST(AStarMoving, CrossingBoxForcesAWait) {
  const std::vector<DynamicObstacle> obs{movingBox({1.0, 1.4, 2.4}, {3.0, 0.6, 1.0}, {0.0, -0.3, 0.0})};
  const Eigen::Vector3d start(0.5, 0.0, 1.0), goal(5.5, 0.0, 1.0);
  const Outcome known = plan(corridorScene(), obs, start, goal, RadiusMode::Adaptive);
  const Outcome ignorant = plan(corridorScene(), obs, start, goal, RadiusMode::Adaptive, true);
  expectDemandedAndFree(known, ignorant, obs);
  const auto& w = known.result.waypoints;
  // It arrives after the box has gone, and it (nearly) stops on the way: a wait.
  EXPECT_GT(w.back().t, 3.5);
  double slowest = 1e9;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) slowest = std::min(slowest, w[i].v.norm());
  EXPECT_LT(slowest, 0.3);
}

// The same wait shifted by the problem's start time: a replan at scene time 2 s sees the box
// where it is at 2 s (closing the corridor until 3.5 s), not where it started.
TEST(AStarMoving, StartTimeShiftsTheObstacleClock) {
  const std::vector<DynamicObstacle> obs{movingBox({1.0, 1.4, 2.4}, {3.0, 0.6, 1.0}, {0.0, -0.3, 0.0})};
  const Eigen::Vector3d start(0.5, 0.0, 1.0), goal(5.5, 0.0, 1.0);
  const Outcome known = plan(corridorScene(), obs, start, goal, RadiusMode::Adaptive, false, 2.0);
  ASSERT_EQ(known.result.status, PlanStatus::Success) << known.result.message;
  EXPECT_LT(firstMovingCollision(obs, 0.1, 2.0, known.result.waypoints), 0.0);
  // Flown from t = 0 the same path meets the box.
  EXPECT_GE(firstMovingCollision(obs, 0.1, 0.0, known.result.waypoints), 0.0);
}

// A sphere parked on the straight line for the whole run in an open scene: the path goes round.
TEST(AStarMoving, ParkedObstacleForcesADetour) {
  DynamicObstacle sphere;
  sphere.shape = DynamicObstacle::Shape::Sphere;
  sphere.radius = 0.5;
  sphere.motion.start = Eigen::Vector3d(3.0, 0.0, 1.0);
  sphere.motion.velocity = Eigen::Vector3d(0.0, 0.0, 0.0);
  const std::vector<DynamicObstacle> obs{sphere};
  const Eigen::Vector3d start(0.5, 0.0, 1.0), goal(5.5, 0.0, 1.0);
  const Outcome known = plan(openScene(), obs, start, goal, RadiusMode::Adaptive);
  const Outcome ignorant = plan(openScene(), obs, start, goal, RadiusMode::Adaptive, true);
  expectDemandedAndFree(known, ignorant, obs);
  double offLine = 0.0;
  for (const Waypoint& w : known.result.waypoints)
    offLine = std::max(offLine, std::hypot(w.p.y(), w.p.z() - 1.0));
  EXPECT_GT(offLine, 0.5 + kRMin);
}

// A full wall with a 0.9 m gap, and a box held in half of it: the 0.46 m left is open below
// r = 0.18 only (r_max + margin = 0.261 > 0.23). Max-size finds no way; adaptive shrinks through.
TEST(AStarMoving, NarrowingObstacleForcesAShrink) {
  Primitive wall;
  wall.kind = Primitive::Kind::Wall;
  wall.centre = Eigen::Vector3d(3.0, 0.0, 1.0);
  wall.size = Eigen::Vector3d(0.2, 6.0, 2.0);
  Primitive::Gap gap;
  gap.centre = wall.centre;
  gap.width = 0.9;
  gap.height = 0.8;
  wall.gaps.push_back(gap);
  const ScenePtr scene = sceneFromPrimitives("wide_gap", {wall}, wallBounds(), 0.05);
  // Held in y in [0.01, 0.45] over the gap's height, drifting slowly upwards (it still covers it).
  const std::vector<DynamicObstacle> obs{movingBox({0.2, 0.44, 3.0}, {3.0, 0.23, 0.5}, {0.0, 0.0, 0.02})};
  const Eigen::Vector3d start(1.0, 0.0, 1.0), goal(5.0, 0.0, 1.0);
  const Outcome known = plan(scene, obs, start, goal, RadiusMode::Adaptive);
  const Outcome ignorant = plan(scene, obs, start, goal, RadiusMode::Adaptive, true);
  expectDemandedAndFree(known, ignorant, obs);
  double rMin = 1e9;
  for (const Waypoint& w : known.result.waypoints) rMin = std::min(rMin, w.r);
  EXPECT_LT(rMin, 0.23 - 0.05);  // half the free 0.46 m minus the margin
  const Outcome maxSize = plan(scene, obs, start, goal, RadiusMode::MaxSize, false, 0.0, 3.0);
  EXPECT_NE(maxSize.result.status, PlanStatus::Success);
}

}  // namespace
}  // namespace morphplan::test
