// The `crossing` preset and `--moving-obstacles` for narrow_gaps and pillars: seeded bytes, a
// gap only a shrunken robot fits, obstacles that cross at the chosen speed and stay inside the
// corridor, and static layouts unchanged by adding movers.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/scene_generator.h"
#include "scene_test_util.h"

namespace morphplan {
namespace {

SceneGeneratorOptions withMovers(int count, double speed) {
  SceneGeneratorOptions o;
  o.movingObstacles = count;
  o.obstacleSpeedMps = speed;
  return o;
}

std::string yamlOf(const Scene& s) {
  return sceneToYaml(s, s.name + ".bt");
}

TEST(CrossingPreset, SameSeedSameBytesOtherSeedOtherScene) {
  for (const char* preset : {"crossing", "narrow_gaps", "pillars"}) {
    const auto o = withMovers(preset == std::string("crossing") ? -1 : 3, 1.0);
    EXPECT_EQ(yamlOf(generateScene(preset, 4, o)), yamlOf(generateScene(preset, 4, o))) << preset;
    EXPECT_NE(yamlOf(generateScene(preset, 4, o)), yamlOf(generateScene(preset, 5, o))) << preset;
  }
}

TEST(CrossingPreset, MoversLeaveTheStaticLayoutAlone) {
  for (const char* preset : {"narrow_gaps", "pillars"}) {
    const Scene plain = generateScene(preset, 9), moving = generateScene(preset, 9, withMovers(4, 0.5));
    EXPECT_TRUE(plain.dynamicObstacles.empty());
    ASSERT_EQ(moving.dynamicObstacles.size(), 4u) << preset;
    EXPECT_EQ(test::occupiedKeys(*plain.octree), test::occupiedKeys(*moving.octree)) << preset;
    EXPECT_EQ(plain.primitives.size(), moving.primitives.size());
  }
}

// The obstacle's half extents along each axis.
Eigen::Vector3d halfExtents(const DynamicObstacle& o) {
  switch (o.shape) {
    case DynamicObstacle::Shape::Box: return 0.5 * o.size;
    case DynamicObstacle::Shape::Cylinder: return Eigen::Vector3d(o.radius, o.radius, 0.5 * o.height);
    case DynamicObstacle::Shape::Sphere: break;
  }
  return Eigen::Vector3d::Constant(o.radius);
}

TEST(CrossingPreset, ObstaclesCrossAtTheChosenSpeedInsideTheCorridor) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scene s = generateScene("crossing", seed, withMovers(5, 1.5));
    ASSERT_EQ(s.dynamicObstacles.size(), 5u);
    EXPECT_EQ(s.dynamicObstacles[0].name, "gap_crosser_0");
    for (const DynamicObstacle& o : s.dynamicObstacles) {
      EXPECT_NO_THROW(o.validate(o.name));
      EXPECT_DOUBLE_EQ(o.maxSpeed(), 1.5) << o.name;
      double yMin = 1e9, yMax = -1e9;
      for (double t = 0.0; t < 20.0; t += 0.01) {
        const Eigen::Vector3d c = o.centreAt(t), h = halfExtents(o);
        EXPECT_TRUE(((c - h).array() >= s.bounds.min.array() - 1e-9).all()) << o.name << " t " << t;
        EXPECT_TRUE(((c + h).array() <= s.bounds.max.array() + 1e-9).all()) << o.name << " t " << t;
        EXPECT_DOUBLE_EQ(o.velocityAt(t).norm(), 1.5);
        yMin = std::min(yMin, c.y() - h.y());
        yMax = std::max(yMax, c.y() + h.y());
        // Start and goal stay clear of every obstacle at every time (robot at r_max).
        for (const auto& e : {*s.start, *s.goal})
          EXPECT_GT((c - e.position).norm(), o.boundingRadius() + *e.radius) << o.name;
      }
      // Crossing: over 20 s at 1.5 m/s each sweeps the whole width (to the 15 mm a 10 ms sample
      // moves).
      EXPECT_LT(yMin, s.bounds.min.y() + 0.02) << o.name;
      EXPECT_GT(yMax, s.bounds.max.y() - 0.02) << o.name;
    }
  }
}

TEST(CrossingPreset, TheGapFitsOnlyAShrunkenRobotAndTheGuardSweepsItsMouth) {
  const SceneGeneratorOptions o;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scene s = generateScene("crossing", seed);
    ASSERT_EQ(s.primitives.size(), 1u);
    const Primitive& wall = s.primitives[0];
    ASSERT_EQ(wall.gaps.size(), 1u);
    const Primitive::Gap& g = wall.gaps[0];
    const double width = test::freeRun(*s.octree, g.centre, 1),
                 height = test::freeRun(*s.octree, g.centre, 2);
    EXPECT_GT(width, 2 * o.rMin + 0.1 - 1e-9) << seed;
    EXPECT_LT(width, 2 * o.rMax) << seed;
    EXPECT_GT(height, 2 * o.rMax);
    // A disc of r_max cannot pass the gap, one of r_min + 5 mm can, and the open end is the
    // max-size detour: both reach the goal at flight height.
    const test::VoxelGrid grid = test::voxelGrid(*s.octree, s.bounds);
    const Eigen::Vector3i a = grid.cellOf(s.start->position), b = grid.cellOf(s.goal->position);
    EXPECT_TRUE(test::reachable(grid, test::discFree(grid, o.rMax), a, b));
    EXPECT_TRUE(test::reachable(grid, test::discFree(grid, o.rMin + 0.005), a, b));
    // The guard's line is in front of the wall and its sweep covers the gap.
    const DynamicObstacle& guard = s.dynamicObstacles.at(0);
    EXPECT_LT(guard.centreAt(0).x(), wall.centre.x() - 0.5 * wall.size.x() - halfExtents(guard).x() - 0.4);
    EXPECT_LE(guard.motion.boxMin.y(), g.centre.y());
    EXPECT_GE(guard.motion.boxMax.y(), g.centre.y());
  }
}

TEST(CrossingPreset, SpeedZeroStandsStill) {
  const Scene s = generateScene("crossing", 2, withMovers(3, 0.0));
  for (const DynamicObstacle& o : s.dynamicObstacles) {
    EXPECT_EQ(o.maxSpeed(), 0.0);
    EXPECT_EQ(o.centreAt(7.0), o.centreAt(0.0));
  }
}

TEST(CrossingPreset, BadOptionsAreInputErrors) {
  auto expectError = [](const std::string& preset, const SceneGeneratorOptions& o, const std::string& where) {
    try {
      generateScene(preset, 1, o);
      ADD_FAILURE() << preset << ": generated";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), where) << e.what();
    }
  };
  expectError("crossing", withMovers(3, -0.5), "obstacleSpeed");
  expectError("crossing", withMovers(3, 1e9), "obstacleSpeed");
  expectError("narrow_gaps", withMovers(-2, 1.0), "movingObstacles");
  expectError("grasp_transport", withMovers(2, 1.0), "movingObstacles");
}

}  // namespace
}  // namespace morphplan
