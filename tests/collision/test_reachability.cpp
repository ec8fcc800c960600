// checkReachability and its per-voxel test: verdicts on enclosed rooms and a shaft only a shrunk
// body gets through, and soundness against the exact FCL checker (every free pose's voxel passes,
// every FCL-free straight motion is reachable).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "collision/fcl_checker.h"
#include "collision/reachability.h"
#include "collision/reachability_cell.h"
#include "collision_test_util.h"

namespace morphplan {
namespace {

constexpr double kRMin = 0.131, kRMax = 0.211, kHeight = 0.10;

ReachabilityResult check(const Scene& scene, const DistanceField& field, const Eigen::Vector3d& start,
                         const Eigen::Vector3d& goal, double radius) {
  ReachabilityOptions o;
  o.horizontalRadiusM = radius;
  return checkReachability(field, scene.bounds, start, goal, cylinderCentreClearance(radius, kHeight), o);
}

/** A uniformly random rotation (any tilt, upside down included) from four normal deviates. */
Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

TEST(Reachability, EnclosedGoalAndStartAreNamed) {
  const ScenePtr scene = test::sealedGoalScene();
  const auto field = DistanceField::fromScene(*scene);
  const Eigen::Vector3d outside(1.0, 0.0, 1.0), inside(5.0, 0.0, 1.0);
  const ReachabilityResult g = check(*scene, *field, outside, inside, kRMin);
  EXPECT_EQ(g.verdict, Reachability::GoalEnclosed) << g.message;
  EXPECT_NE(g.message.find("the goal (5.00, 0.00, 1.00)"), std::string::npos) << g.message;
  // The free inside of the room is 1.1 m on a side; the flood holds no more than that.
  EXPECT_GT(g.enclosedVolumeM3, 0.1);
  EXPECT_LT(g.enclosedVolumeM3, 1.1 * 1.1 * 1.1);
  const ReachabilityResult s = check(*scene, *field, inside, outside, kRMin);
  EXPECT_EQ(s.verdict, Reachability::StartEnclosed) << s.message;
  EXPECT_NE(s.message.find("the start (5.00, 0.00, 1.00)"), std::string::npos) << s.message;
  EXPECT_DOUBLE_EQ(s.enclosedVolumeM3, g.enclosedVolumeM3);
  // Both ends inside the room: connected.
  EXPECT_TRUE(check(*scene, *field, inside, inside + Eigen::Vector3d(0.3, 0.2, -0.2), kRMax).reachable());
}

TEST(Reachability, WallWithAGapIsReachableAtEveryRadius) {
  // The wall can be bypassed around its ends, so even r_max gets through.
  const ScenePtr scene = test::wallScene();
  const auto field = DistanceField::fromScene(*scene);
  for (double r : {kRMin, kRMax}) {
    const ReachabilityResult res = check(*scene, *field, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, r);
    EXPECT_TRUE(res.reachable()) << r << ": " << res.message;
    EXPECT_GT(res.visitedCells, 0u);
  }
}

TEST(Reachability, ShaftOpensOnlyToTheSmallBody) {
  const ScenePtr scene = test::shaftScene();
  const auto field = DistanceField::fromScene(*scene);
  const Eigen::Vector3d start = scene->start->position, goal = scene->goal->position;
  EXPECT_TRUE(check(*scene, *field, start, goal, kRMin).reachable());
  const ReachabilityResult big = check(*scene, *field, start, goal, kRMax - 1e-3);
  EXPECT_EQ(big.verdict, Reachability::GoalEnclosed) << big.message;
  // The clearance ball alone (no horizontal diameter) cannot tell the two apart.
  EXPECT_TRUE(checkReachability(*field, scene->bounds, start, goal, cylinderCentreClearance(kRMax, kHeight))
                  .reachable());
}

TEST(Reachability, UndecidedCasesSayReachable) {
  const ScenePtr scene = test::sealedGoalScene();
  const auto field = DistanceField::fromScene(*scene);
  // Goal inside the room's wall: its voxel fails, nothing can be said.
  const ReachabilityResult wall = check(*scene, *field, {1.0, 0.0, 1.0}, {5.6, 0.0, 1.0}, kRMin);
  EXPECT_TRUE(wall.reachable());
  EXPECT_NE(wall.message.find("not decided"), std::string::npos) << wall.message;
  // No time at all: the cap ends the floods before either runs out.
  ReachabilityOptions o;
  o.timeBudgetS = 0.0;
  const ReachabilityResult capped = checkReachability(*field, scene->bounds, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0},
                                                      cylinderCentreClearance(kRMin, kHeight), o);
  EXPECT_TRUE(capped.reachable());
  EXPECT_NE(capped.message.find("time cap"), std::string::npos) << capped.message;
}

/** Largest radius in [lo, hi] at which `pose` is FCL-free (bisection; lo when even lo collides,
 *  hi when hi is free): poses on the edge of collision, where the test is tightest. */
double largestFreeRadius(const FclCollisionChecker& fcl, BodyPose pose, double lo, double hi) {
  pose.radius = hi;
  if (!fcl.inCollision(pose)) return hi;
  for (int i = 0; i < 24; ++i) {
    pose.radius = 0.5 * (lo + hi);
    (fcl.inCollision(pose) ? hi : lo) = pose.radius;
  }
  return lo;
}

/** Every FCL-free pose (any attitude) near the obstacles of `scene`, at the largest radius it is
 *  free with, has its centre's voxel pass the test at that radius: the test is a necessary
 *  condition, checked where it is tightest. */
void expectFreePosesPass(const Scene& scene, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                         int samples) {
  const auto field = DistanceField::fromScene(scene);
  const FclCollisionChecker fcl(scene, BodyShape{kHeight, std::nullopt});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int edge = 0;
  for (int i = 0; i < samples; ++i) {
    BodyPose pose;
    pose.position = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    // Half of them upright (the common case, tightest in the horizontal diameter).
    pose.rotation = i % 2 == 0 ? Eigen::Matrix3d::Identity() : randomRotation(rng);
    pose.radius = 0.02;
    if (fcl.inCollision(pose)) continue;
    const double r = largestFreeRadius(fcl, pose, 0.02, 0.4);
    if (r >= 0.4) continue;
    ++edge;
    ReachabilityOptions o;
    o.horizontalRadiusM = r;
    const ReachabilityCellTest cell(*field, scene.bounds, cylinderCentreClearance(r, kHeight), o);
    const Eigen::Vector3i v = cell.voxelOf(pose.position);
    ASSERT_TRUE(cell.inRegion(v) && cell.passes(v))
        << "free pose at " << pose.position.transpose() << ", r = " << r << ", rotation\n"
        << pose.rotation;
  }
  // The samples must exercise the test on the edge of collision, not only in open space.
  EXPECT_GT(edge, samples / 10);
}

TEST(ReachabilityCell, EveryFreePoseOfTheShaftPasses) {
  const ScenePtr scene = test::shaftScene();
  expectFreePosesPass(*scene, {0.2, 0.2, 0.8}, {1.0, 1.0, 1.35}, 3000);
  // On the hole's axis at the slab's level every horizontal diameter is blocked at the hole's
  // radius: the tightest spot there is.
  expectFreePosesPass(*scene, {0.59, 0.59, 1.0}, {0.61, 0.61, 1.1}, 400);
}

TEST(ReachabilityCell, EveryFreePoseOfTheWallGapPasses) {
  const ScenePtr scene = test::wallScene();
  expectFreePosesPass(*scene, {2.6, -0.4, 0.6}, {3.4, 0.4, 1.4}, 3000);
}

TEST(ReachabilityCell, EveryFreePoseOfTheRoomPasses) {
  // 0.1 m voxels: the coarse end of the discretisation slack.
  const Scene scene = test::roomScene();
  expectFreePosesPass(scene, {1.5, 0.0, 0.1}, {2.7, 4.0, 2.0}, 2000);
  expectFreePosesPass(scene, {0.5, 2.5, 0.1}, {1.5, 3.5, 2.0}, 2000);
}

TEST(Reachability, FclFreeStraightMotionsAreReachable) {
  // Random straight upright motions at r_min that the exact checker finds free at 1 cm steps:
  // the check must connect their ends.
  const Scene scene = test::roomScene();
  const auto field = DistanceField::fromScene(scene);
  const FclCollisionChecker fcl(scene, BodyShape{kHeight, std::nullopt});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int motions = 0;
  for (int i = 0; i < 400 && motions < 40; ++i) {
    const Eigen::Vector3d a(4 * u(rng), 4 * u(rng), 0.2 + 1.8 * u(rng));
    const Eigen::Vector3d b = a + Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, 0.5 * (u(rng) - 0.5)) * 1.5;
    bool free = true;
    const int steps = static_cast<int>((b - a).norm() / 0.01) + 1;
    for (int k = 0; k <= steps && free; ++k) {
      BodyPose pose;
      pose.position = a + (b - a) * (static_cast<double>(k) / steps);
      pose.radius = kRMin;
      free = !fcl.inCollision(pose);
    }
    if (!free) continue;
    ++motions;
    const ReachabilityResult res = check(scene, *field, a, b, kRMin);
    EXPECT_TRUE(res.reachable()) << a.transpose() << " -> " << b.transpose() << ": " << res.message;
  }
  EXPECT_GE(motions, 20);
}

}  // namespace
}  // namespace morphplan
