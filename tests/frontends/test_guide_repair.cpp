// The guide's repair (kinodynamic_astar.cpp stage 3, GuideDistanceField::setClosedBlocks,
// findNarrowPassages' `blocked`): a slot the guide's coarse openness test admits but no body
// passes makes the guided search flood in front of it; the repaired guide closes it.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/scene.h"
#include "frontend_test_support.h"
#include "plugins/frontends/guide_distance_field.h"
#include "plugins/frontends/kinodynamic_astar.h"
#include "plugins/frontends/narrow_passage.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/files.h"
#include "tests/factory/problems.h"

namespace morphplan::test {
namespace {

constexpr double kRMin = 0.131, kMargin = 0.05;

/** A wall at x = 4 (0.2 m thick) between two rooms: a 0.30 m slot at y = 0, z in [0.5, 1.5]
 *  (body-centre distance 0.15 m: open for the guide's threshold r_min + margin - 0.05 = 0.131 m,
 *  too narrow for r_min + margin = 0.181 m), and a 0.8 m door at y in [1.8, 2.6], z in [0.3, 1.8]. */
ScenePtr slotScene() {
  Bounds b;
  b.min = Eigen::Vector3d(0.0, -3.0, 0.0);
  b.max = Eigen::Vector3d(8.0, 3.0, 2.0);
  auto wall = [](double y0, double y1, double z0, double z1) {
    return box({4.0, 0.5 * (y0 + y1), 0.5 * (z0 + z1)}, {0.2, y1 - y0, z1 - z0});
  };
  return sceneFromPrimitives("slot",
                             {wall(-3.0, -0.15, 0.0, 2.0), wall(-0.15, 0.2, 0.0, 0.5),
                              wall(-0.15, 0.2, 1.5, 2.0), wall(0.2, 1.8, 0.0, 2.0), wall(1.8, 2.6, 0.0, 0.3),
                              wall(1.8, 2.6, 1.8, 2.0), wall(2.6, 3.0, 0.0, 2.0)},
                             b, 0.05);
}

const Eigen::Vector3d kStart(2.0, 0.0, 1.0), kGoal(6.0, 0.0, 1.0);

TEST(GuideRepair, TheSlotIsReportedBlockedAndItsBlockIsClosed) {
  const PlanningProblem pb = makeProblem(slotScene(), kStart, kGoal, RadiusMode::Adaptive, 5.0);
  const ShapeClearance* c = pb.collision.clearance.get();
  const StateClearanceFn sc = [c](const Eigen::Vector3d& p, double r) { return c->clearance(p, r); };
  GuideDistanceField guide;
  guide.build(*pb.collision.field, pb.scene->bounds, kGoal, 0.2, kRMin + kMargin, 0.05, {}, kStart);
  // The guide goes through the slot: about the straight 4 m, far less than round by the door.
  ASSERT_GT(guide.distance(kStart), 0.0);
  EXPECT_LT(guide.distance(kStart), 4.5);
  // No body of radius >= r_min keeps the margin in the slot.
  EXPECT_LT(c->clearance({4.0, 0.0, 1.0}, kRMin), kMargin);
  NarrowPassageOptions o;
  std::vector<Eigen::Vector3d> blocked;
  findNarrowPassages(guide, *c, sc, kStart, kGoal, o, &blocked);
  ASSERT_EQ(blocked.size(), 1u);
  EXPECT_NEAR(blocked[0].x(), 4.0, 0.3);
  EXPECT_NEAR(blocked[0].y(), 0.0, 0.3);
  // Closed, its block has no open cell and the guide's route from the start is no shorter.
  const double before = guide.distance(kStart);
  guide.setClosedBlocks(blocked);
  guide.build(*pb.collision.field, pb.scene->bounds, kGoal, 0.2, kRMin + kMargin, 0.05, {}, kStart);
  const Eigen::Vector3i b =
      ((blocked[0] - pb.scene->bounds.min) / guide.resolution()).array().floor().cast<int>();
  EXPECT_EQ(guide.cellMask(b.x(), b.y(), b.z()), 0);
  EXPECT_GE(guide.distance(kStart), before - 1e-9);
  // The goal's block stays open whatever is asked.
  guide.setClosedBlocks({kGoal});
  guide.build(*pb.collision.field, pb.scene->bounds, kGoal, 0.2, kRMin + kMargin, 0.05, {}, kStart);
  EXPECT_NEAR(guide.distance(kStart), before, 1e-9);
}

// The shipped geb079 demo query: the guide as built routes through a door into the goal's room
// that no body passes (x ~ 21, y ~ -1.5); the search flooded the corridor in front of it for
// 8,832 expansions. Stalled after 500, it restarts with the door closed in the guide.
TEST(GuideRepair, Geb079DemoQueryRestartsWithTheRepairedGuide) {
  const ScenePtr scene = loadScene(sourcePath("configs/scenes/geb079_demo.yaml"));
  const PlanningProblem pb =
      makeProblem(scene, scene->start->position, scene->goal->position, RadiusMode::Adaptive, 60.0);
  KinodynamicAStarConfig off;
  off.guideRepairs = 0;
  const FrontEndResult repaired = KinodynamicAStar(KinodynamicAStarConfig{}).plan(pb);
  const FrontEndResult asBuilt = KinodynamicAStar(off).plan(pb);
  ASSERT_EQ(repaired.status, PlanStatus::Success) << repaired.message;
  ASSERT_EQ(asBuilt.status, PlanStatus::Success) << asBuilt.message;
  const Verification v = verifyPath(pb, repaired.waypoints);
  EXPECT_TRUE(v.collisionFree && v.withinLimits && v.radiusInRange) << v.detail;
  EXPECT_LT(4 * repaired.stats.expandedNodes, asBuilt.stats.expandedNodes)
      << "as built " << asBuilt.stats.expandedNodes << ", repaired " << repaired.stats.expandedNodes;
  EXPECT_LE(repaired.stats.cost, asBuilt.stats.cost * 1.05);
}

}  // namespace
}  // namespace morphplan::test
