// The coarse obstacle-aware distance-to-go of the kinodynamic A* guide heuristic.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "collision/distance_field.h"
#include "core/errors.h"
#include "core/params.h"
#include "core/scene_generator.h"
#include "frontend_test_support.h"
#include "plugins/frontends/guide_distance_field.h"
#include "plugins/frontends/kinodynamic_astar.h"

namespace morphplan::test {
namespace {

constexpr double kRMin = 0.131, kRMax = 0.211, kMargin = 0.05;

TEST(GuideDistanceField, OpenSceneMatchesStraightLine) {
  const ScenePtr scene = openScene();
  const DistanceFieldPtr field = DistanceField::fromScene(*scene);
  GuideDistanceField guide;
  const Eigen::Vector3d goal(5.0, 0.0, 1.0);
  guide.build(*field, scene->bounds, goal, 0.2, kRMin + kMargin, 0.1);
  ASSERT_TRUE(guide.valid());
  const Eigen::Vector3d p(1.0, 0.0, 1.0);
  const double d = guide.distance(p);
  // Along a grid axis the 26-connected distance is exact up to the one-diagonal allowance of a
  // Dijkstra block (two cells).
  EXPECT_DOUBLE_EQ(guide.resolution(), 0.4);
  EXPECT_NEAR(d, (goal - p).norm() - std::sqrt(3.0) * guide.resolution(), guide.resolution() + 0.01);
  EXPECT_LE(d, (goal - p).norm());
  EXPECT_DOUBLE_EQ(guide.distance(Eigen::Vector3d(100, 0, 0)), -1.0);  // outside the grid
}

TEST(GuideDistanceField, GapOpenForMinRadiusClosedForMaxRadius) {
  const ScenePtr scene = wallScene();
  const DistanceFieldPtr field = DistanceField::fromScene(*scene);
  const Eigen::Vector3d start(1.5, 0.0, 1.0), goal(4.5, 0.0, 1.0);
  GuideDistanceField small, large;
  small.build(*field, scene->bounds, goal, 0.2, kRMin + kMargin, 0.05);
  large.build(*field, scene->bounds, goal, 0.2, kRMax + kMargin, 0.05);
  const double straight = (goal - start).norm();
  // r_min body: through the 0.40 m gap, close to the straight line.
  EXPECT_LT(small.distance(start), straight + 0.3);
  // r_max body: the gap is closed; the way round the wall's ends (|y| > 2) is much longer.
  EXPECT_GT(large.distance(start), straight + 2.0);
  EXPECT_LT(small.openCells(), std::size_t(5000000));
  EXPECT_GT(large.distance(start), small.distance(start));
}

TEST(GuideDistanceField, SealedGoalUnreachable) {
  const ScenePtr scene = sealedGoalScene();
  const DistanceFieldPtr field = DistanceField::fromScene(*scene);
  GuideDistanceField guide;
  guide.build(*field, scene->bounds, Eigen::Vector3d(5.0, 0.0, 1.0), 0.2, kRMin + kMargin, 0.1);
  EXPECT_LT(guide.distance(Eigen::Vector3d(1.0, 0.0, 1.0)), 0.0);  // not reached
  EXPECT_GE(guide.distance(Eigen::Vector3d(5.0, 0.0, 1.0)), 0.0);  // the goal's own cell
}

// Regression: reading the best voxel anywhere in a cell let two cells on both sides of a wall
// thinner than a cell both open, so the grid leaked through the sealed box's 0.1 m walls.
TEST(GuideDistanceField, DoesNotLeakThroughWallsThinnerThanACell) {
  const ScenePtr scene = sealedGoalScene();
  const DistanceFieldPtr field = DistanceField::fromScene(*scene);
  for (const double tol : {0.0, 0.05, 0.1}) {
    GuideDistanceField guide;
    guide.build(*field, scene->bounds, Eigen::Vector3d(5.0, 0.0, 1.0), 0.2, kRMin + kMargin, tol);
    EXPECT_LT(guide.distance(Eigen::Vector3d(1.0, 0.0, 1.0)), 0.0) << tol;
  }
}

// The radius penalty makes the tight gap cost more than its length, but it stays cheaper than
// the way round the wall; the descent path goes through the gap.
TEST(GuideDistanceField, RadiusPenaltyRaisesTheGapCostAndTheDescentUsesTheGap) {
  const ScenePtr scene = wallScene();
  const DistanceFieldPtr field = DistanceField::fromScene(*scene);
  const Eigen::Vector3d start(1.5, 0.0, 1.0), goal(4.5, 0.0, 1.0);
  GuideDistanceField plain, weighted;
  plain.build(*field, scene->bounds, goal, 0.2, kRMin + kMargin, 0.05);
  weighted.build(*field, scene->bounds, goal, 0.2, kRMin + kMargin, 0.05,
                 GuideCostModel{2.0, kRMin, kRMax, kRMax, kMargin});
  EXPECT_GT(weighted.distance(start), plain.distance(start) + 0.05);
  EXPECT_LT(weighted.distance(start), (goal - start).norm() + 1.0);
  const std::vector<Eigen::Vector3d> path = weighted.descentPath(start);
  ASSERT_GE(path.size(), 3u);
  bool crossedInGap = false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (path[i].x() <= 3.0 && path[i + 1].x() > 3.0) crossedInGap = std::abs(path[i].y()) < 0.5;
  EXPECT_TRUE(crossedInGap);
  EXPECT_LT(weighted.cellClearance(Eigen::Vector3d(3.0, 0.0, 1.0)), kRMax + kMargin);
  EXPECT_GT(weighted.cellClearance(Eigen::Vector3d(1.5, 0.0, 1.0)), kRMax + kMargin);
}

TEST(GuideDistanceField, RejectsBadResolution) {
  const ScenePtr scene = openScene();
  const DistanceFieldPtr field = DistanceField::fromScene(*scene);
  GuideDistanceField guide;
  EXPECT_THROW(guide.build(*field, scene->bounds, Eigen::Vector3d(5, 0, 1), 0.0, 0.2, 0.1), InputError);
}

TEST(KinodynamicAStarGuide, ConfigKeys) {
  const Params p(YAML::Load("{guide_heuristic: false, guide_resolution_m: 0.25, guide_tolerance_m: 0.0}"),
                 "frontend.params");
  const KinodynamicAStarConfig c = KinodynamicAStarConfig::fromParams(p);
  EXPECT_FALSE(c.guideHeuristic);
  EXPECT_DOUBLE_EQ(c.guideResolution, 0.25);
  EXPECT_DOUBLE_EQ(c.guideTolerance, 0.0);
  EXPECT_DOUBLE_EQ(KinodynamicAStarConfig{}.guideTolerance, 0.05);
  EXPECT_TRUE(KinodynamicAStarConfig{}.guideHeuristic);
  const Params q(YAML::Load("{guide_after_expansions: 0}"), "frontend.params");
  EXPECT_EQ(KinodynamicAStarConfig::fromParams(q).guideAfterExpansions, 0);
}

// On the default narrow-gap scene the plain OBVP heuristic floods the cells in front of the
// walls (tens of thousands of expansions); the guide leads round them in about a thousand.
TEST(KinodynamicAStarGuide, NarrowGapsNeedFewExpansions) {
  auto scene = std::make_shared<Scene>(generateScene("narrow_gaps", 2, SceneGeneratorOptions{}));
  ASSERT_TRUE(scene->start && scene->goal);
  const PlanningProblem pb =
      makeProblem(scene, scene->start->position, scene->goal->position, RadiusMode::Adaptive, 20.0);
  KinodynamicAStarConfig guided;
  const FrontEndResult res = KinodynamicAStar(guided).plan(pb);
  ASSERT_EQ(res.status, PlanStatus::Success) << res.message;
  EXPECT_LT(res.stats.expandedNodes, 3000u);
  KinodynamicAStarConfig plain;
  plain.guideHeuristic = false;
  plain.maxNodes = 20000;  // bounded: the plain search needs far more
  const FrontEndResult ref = KinodynamicAStar(plain).plan(pb);
  EXPECT_TRUE(ref.status != PlanStatus::Success || ref.stats.expandedNodes > 3 * res.stats.expandedNodes);
}

}  // namespace
}  // namespace morphplan::test
