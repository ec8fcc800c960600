// Narrow-passage subgoals of the shape-adaptive kinodynamic A*: the guide path's tight stretches
// become centred straight passages, and the search threads them by shrinking (issue #3).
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
#include "plugins/frontends/narrow_passage.h"
#include "state_spaces/full_shape_validity_checker.h"

namespace morphplan::test {
namespace {

constexpr double kRMin = 0.131, kRMax = 0.211, kMargin = 0.05;

// One passage query: the problem, the state clearance the finder reads (optionally -1e9 outside
// the scene bounds, as the A* gives it) and the guide grid built towards the goal.
struct PassageCase {
  PassageCase(const ScenePtr& scene, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
              RadiusMode mode, bool boundsAware = false, const GuideCostModel& costs = {})
      : pb(makeProblem(scene, start, goal, mode, 5.0)), clr(*pb.collision.clearance) {
    const ShapeClearance* c = pb.collision.clearance.get();
    if (boundsAware) {
      const BodyExtent extent = BodyExtent::of(*c);
      const Bounds bounds = scene->bounds;
      sc = [c, extent, bounds](const Eigen::Vector3d& p, double r) {
        return extent.inside(bounds, p, r) ? c->clearance(p, r) : -1e9;
      };
    } else {
      sc = [c](const Eigen::Vector3d& p, double r) { return c->clearance(p, r); };
    }
    guide.build(*pb.collision.field, scene->bounds, goal, 0.2, kRMin + kMargin, 0.05, costs);
  }
  PlanningProblem pb;
  const ShapeClearance& clr;
  StateClearanceFn sc;
  GuideDistanceField guide;
};

// A wall at x = 3 with one 0.40 m gap at (3, 0, 1) and the way round it over 1 m beyond |y| = 2:
// the gap saves about 4 m.
TEST(NarrowPassage, WallGapIsFoundCentredAndAlongTheWallNormal) {
  const ScenePtr scene = wallScene();
  const PassageCase q(scene, {1.5, 0.0, 1.0}, {4.5, 0.0, 1.0}, RadiusMode::Adaptive, true,
                      GuideCostModel{2.0, kRMin, kRMax, kRMax, kMargin});
  const PlanningProblem& pb = q.pb;
  const ShapeClearance& clr = q.clr;
  const StateClearanceFn& sc = q.sc;
  const GuideDistanceField& guide = q.guide;
  // Through the gap (about 3 m plus the radius penalty), not round the wall (> 7 m).
  EXPECT_LT(guide.distance({1.5, 0.0, 1.0}), 4.0);
  NarrowPassageOptions o;
  const std::vector<NarrowPassage> ps =
      findNarrowPassages(guide, clr, sc, {1.5, 0.0, 1.0}, {4.5, 0.0, 1.0}, o);
  ASSERT_EQ(ps.size(), 1u);
  const NarrowPassage& p = ps[0];
  EXPECT_GT(p.axis.x(), 0.98);
  EXPECT_NEAR(p.centre.y(), 0.0, 0.01);  // the window for the centre at r_min is about +-2 cm
  EXPECT_NEAR(p.centre.z(), 1.0, 0.15);
  EXPECT_LT(p.entry.x(), 2.9);  // wall faces at x = 2.9 and 3.1
  EXPECT_GT(p.exit.x(), 3.1);
  EXPECT_GE(p.radius, kRMin);
  EXPECT_LT(p.radius, 0.2 - kMargin);  // half the gap minus the margin
  EXPECT_GE(p.minClearance, kMargin);
  // The straight segment at the passage radius is free for the exact FCL checker.
  for (int i = 0; i <= 100; ++i) {
    BodyPose pose;
    pose.position = p.entry + (p.exit - p.entry) * (i / 100.0);
    pose.radius = p.radius;
    EXPECT_FALSE(pb.collision.checker->inCollision(pose)) << i;
  }
}

TEST(NarrowPassage, NoneInOpenSpaceOrForAFixedRadius) {
  const PassageCase q(openScene(), {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::Adaptive);
  const ShapeClearance& clr = q.clr;
  const StateClearanceFn& sc = q.sc;
  const GuideDistanceField& guide = q.guide;
  EXPECT_TRUE(
      findNarrowPassages(guide, clr, sc, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, NarrowPassageOptions{}).empty());
  NarrowPassageOptions fixed;
  fixed.rLo = fixed.rHi = kRMax;
  EXPECT_TRUE(findNarrowPassages(guide, clr, sc, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, fixed).empty());
}

TEST(NarrowPassage, CentreInPlaneClimbsToTheMiddleOfTheGap) {
  const ScenePtr scene = wallScene();
  const PlanningProblem pb = makeProblem(scene, {1.5, 0.0, 1.0}, {4.5, 0.0, 1.0}, RadiusMode::Adaptive, 5.0);
  const ShapeClearance& clr = *pb.collision.clearance;
  const StateClearanceFn sc = [&](const Eigen::Vector3d& p, double r) { return clr.clearance(p, r); };
  Eigen::Vector3d p(3.0, 0.05, 1.02);  // 5 cm off centre: the r_min body violates the margin
  ASSERT_LT(clr.clearance(p, kRMin), kMargin);
  const double c = centreInPlane(clr, sc, p, Eigen::Vector3d::UnitX(), kRMin);
  EXPECT_DOUBLE_EQ(p.x(), 3.0);  // stays in the plane
  EXPECT_NEAR(p.y(), 0.0, 0.01);
  EXPECT_GE(c, kMargin);
}

Verification expectVerified(const PlanningProblem& pb, const FrontEndResult& res) {
  const Verification v = verifyPath(pb, res.waypoints);
  EXPECT_TRUE(v.collisionFree) << v.detail;
  EXPECT_TRUE(v.withinLimits) << v.detail;
  EXPECT_TRUE(v.radiusInRange) << v.detail;
  return v;
}

TEST(AStarNarrowPassages, AdaptiveShrinksThroughTheWallGap) {
  const ScenePtr scene = wallScene();
  const PlanningProblem pb = makeProblem(scene, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::Adaptive, 5.0);
  const FrontEndResult res = KinodynamicAStar(KinodynamicAStarConfig{}).plan(pb);
  ASSERT_EQ(res.status, PlanStatus::Success) << res.message;
  const Verification v = expectVerified(pb, res);
  EXPECT_LT(v.minRadius, 0.17);
  EXPECT_LT(res.stats.pathLength, 4.0 + 0.5);  // straight is 4 m; round the wall's end > 8 m
  // Crossing the wall plane inside the gap window.
  for (std::size_t i = 0; i + 1 < res.waypoints.size(); ++i) {
    const Waypoint &a = res.waypoints[i], &b = res.waypoints[i + 1];
    if (a.p.x() <= 3.0 && b.p.x() > 3.0) {
      const double s = (3.0 - a.p.x()) / (b.p.x() - a.p.x());
      const Eigen::Vector3d q = a.p + s * (b.p - a.p);
      EXPECT_LT(std::abs(q.y()), 0.2 - kRMin);
      EXPECT_LT(std::abs(q.z() - 1.0), 0.2);
    }
  }
}

// A fixed small radius cannot shrink, but the gap leaves its centre a window of about 2 cm: the
// passage is offered at that radius, and the search threads it instead of flooding the wall.
TEST(AStarNarrowPassages, MinSizeThreadsTheGapAtItsFixedRadius) {
  const PassageCase q(wallScene(), {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::MinSize);
  const PlanningProblem& pb = q.pb;
  const ShapeClearance& clr = q.clr;
  const StateClearanceFn& sc = q.sc;
  const GuideDistanceField& guide = q.guide;
  NarrowPassageOptions fixed;
  fixed.rLo = fixed.rHi = kRMin;
  const std::vector<NarrowPassage> ps =
      findNarrowPassages(guide, clr, sc, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, fixed);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_DOUBLE_EQ(ps[0].radius, kRMin);
  EXPECT_NEAR(ps[0].centre.y(), 0.0, 0.01);
  const FrontEndResult res = KinodynamicAStar(KinodynamicAStarConfig{}).plan(pb);
  ASSERT_EQ(res.status, PlanStatus::Success) << res.message;
  const Verification v = expectVerified(pb, res);
  EXPECT_NEAR(v.minRadius, kRMin, 1e-9);
  EXPECT_LT(res.stats.pathLength, 4.0 + 0.5);
}

TEST(AStarNarrowPassages, MaxSizeTakesTheDetourWithoutPassages) {
  const ScenePtr scene = wallScene();
  const PlanningProblem pb = makeProblem(scene, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::MaxSize, 5.0);
  const FrontEndResult res = KinodynamicAStar(KinodynamicAStarConfig{}).plan(pb);
  ASSERT_EQ(res.status, PlanStatus::Success) << res.message;
  const Verification v = expectVerified(pb, res);
  EXPECT_NEAR(v.minRadius, kRMax, 1e-9);
  EXPECT_GT(res.stats.pathLength, 6.0);
}

// Counts the walls of a generated narrow_gaps scene the path crosses inside a gap window (the
// test reads the gap metadata; the planner does not).
int wallsThroughGaps(const Scene& scene, const std::vector<Waypoint>& wps, int& walls) {
  int through = 0;
  walls = 0;
  for (const Primitive& w : scene.primitives) {
    if (w.kind != Primitive::Kind::Wall) continue;
    ++walls;
    const double x = w.centre.x();
    for (std::size_t i = 0; i + 1 < wps.size(); ++i) {
      const Waypoint &a = wps[i], &b = wps[i + 1];
      if (!(a.p.x() <= x && b.p.x() > x)) continue;
      const Eigen::Vector3d q = a.p + (x - a.p.x()) / (b.p.x() - a.p.x()) * (b.p - a.p);
      for (const Primitive::Gap& g : w.gaps)
        if (std::abs(q.y() - g.centre.y()) < 0.5 * g.width && std::abs(q.z() - g.centre.z()) < 0.5 * g.height)
          ++through;
      break;
    }
  }
  return through;
}

TEST(AStarNarrowPassages, NarrowGapsSeedPassesTheWallsThroughTheirGaps) {
  auto scene = std::make_shared<Scene>(generateScene("narrow_gaps", 1, SceneGeneratorOptions{}));
  ASSERT_TRUE(scene->start && scene->goal);
  const PlanningProblem pb =
      makeProblem(scene, scene->start->position, scene->goal->position, RadiusMode::Adaptive, 20.0);
  const FrontEndResult res = KinodynamicAStar(KinodynamicAStarConfig{}).plan(pb);
  ASSERT_EQ(res.status, PlanStatus::Success) << res.message;
  const Verification v = expectVerified(pb, res);
  EXPECT_LT(v.minRadius, 0.17);
  int walls = 0;
  EXPECT_EQ(wallsThroughGaps(*scene, res.waypoints, walls), walls);
  EXPECT_EQ(walls, 4);
  const double straight = (scene->goal->position - scene->start->position).norm();
  EXPECT_LT(res.stats.pathLength, 1.1 * straight);
  EXPECT_LT(res.stats.expandedNodes, 1000u);
  // Without the passages the lattice does not thread the ~2 cm window: it goes round the ends.
  KinodynamicAStarConfig off;
  off.passages = false;
  PlanningProblem bounded = pb;
  bounded.timeBudgetS = 1.0;
  const FrontEndResult ref = KinodynamicAStar(off).plan(bounded);
  if (ref.status == PlanStatus::Success) {
    EXPECT_GT(ref.stats.pathLength, res.stats.pathLength);
  }
}

TEST(AStarNarrowPassages, SameProblemSameOutput) {
  const ScenePtr scene = wallScene();
  const PlanningProblem pb = makeProblem(scene, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::Adaptive, 5.0);
  const FrontEndResult a = KinodynamicAStar(KinodynamicAStarConfig{}).plan(pb);
  const FrontEndResult b = KinodynamicAStar(KinodynamicAStarConfig{}).plan(pb);
  ASSERT_EQ(a.status, PlanStatus::Success);
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  EXPECT_EQ(a.stats.expandedNodes, b.stats.expandedNodes);
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    EXPECT_EQ(a.waypoints[i].p, b.waypoints[i].p);
    EXPECT_EQ(a.waypoints[i].r, b.waypoints[i].r);
    EXPECT_EQ(a.waypoints[i].t, b.waypoints[i].t);
  }
}

TEST(AStarNarrowPassages, EntryShotLimitCheckUsesTheEndVelocity) {
  DynamicLimits L;
  L.maxVel = 2.0;
  L.maxAcc = 3.0;
  L.maxRadiusRate = 0.3;
  L.maxRadiusAcc = 1.0;
  const Eigen::Vector4d p0(0, 0, 1, 0.211), v0(1.0, 0, 0, 0), p1(2.0, 0, 1, 0.15);
  // Arriving at 1 m/s along x over 2 m in 2 s: gentle.
  EXPECT_TRUE(shotWithinLimits(p0, v0, p1, Eigen::Vector4d(1.0, 0, 0, 0), 2.0, L, 0.131, 0.211));
  // Arriving at 1 m/s against the motion in 1 s needs far more than a_max.
  EXPECT_FALSE(shotWithinLimits(p0, v0, p1, Eigen::Vector4d(-1.0, 0, 0, 0), 1.0, L, 0.131, 0.211));
  // The rest-to-rest overload is the same check with v1 = 0.
  EXPECT_EQ(shotWithinLimits(p0, v0, p1, 1.5, L, 0.131, 0.211),
            shotWithinLimits(p0, v0, p1, Eigen::Vector4d::Zero(), 1.5, L, 0.131, 0.211));
}

TEST(AStarNarrowPassages, ConfigKeys) {
  const Params p(YAML::Load("{passages: false, passage_shot_distance_m: 2.0, passage_speed_fraction: 0.4, "
                            "passage_attempts: 7, guide_radius_penalty: false}"),
                 "frontend.params");
  const KinodynamicAStarConfig c = KinodynamicAStarConfig::fromParams(p);
  EXPECT_FALSE(c.passages);
  EXPECT_DOUBLE_EQ(c.passageShotDistance, 2.0);
  EXPECT_DOUBLE_EQ(c.passageSpeedFraction, 0.4);
  EXPECT_EQ(c.passageAttempts, 7);
  EXPECT_FALSE(c.guideRadiusPenalty);
  const Params bad(YAML::Load("{passage_speed_fraction: 1.5}"), "frontend.params");
  EXPECT_THROW(KinodynamicAStarConfig::fromParams(bad), InputError);
}

}  // namespace
}  // namespace morphplan::test
