// The `dynamic_obstacles:` scene key: every motion law parsed, every bad input an InputError
// naming the key, and a byte-stable round trip through saveScene.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/scene.h"
#include "tests/factory/files.h"

namespace morphplan {
namespace {

const char* kHeader = R"(name: movers
map:
  resolution: 0.1
  primitives:
    - {type: box, centre: [2, 1, 1], size: [0.4, 0.4, 2]}
bounds: {min: [0, 0, 0], max: [5, 2, 2]}
start: {position: [0.5, 1, 1]}
goal: {position: [4.5, 1, 1]}
)";

const char* kGood = R"(dynamic_obstacles:
  - name: walker
    shape: cylinder
    radius_m: 0.25
    height_m: 1.8
    motion:
      constant_velocity: {start: [3, 0.2, 0.9], velocity_mps: [0, 0.5, 0]}
  - shape: box
    size_m: [0.4, 0.3, 0.5]
    motion:
      waypoints:
        - {t_s: 0, position: [1, 1, 1]}
        - {t_s: 2.5, position: [1, 1.5, 1]}
  - name: ball
    shape: sphere
    radius_m: 0.2
    motion:
      bounce: {start: [2.5, 1, 1], velocity_mps: [0.3, -0.4, 0.1], box_min: [2, 0.5, 0.5], box_max: [3, 1.5, 1.5]}
)";

std::string writeScene(const std::string& dirName, const std::string& body) {
  const std::string path = test::scratchDir(dirName) + "/scene.yaml";
  test::writeBytes(path, std::string(kHeader) + body);
  return path;
}

TEST(DynamicObstacleYaml, EveryMotionLawParses) {
  const ScenePtr s = loadScene(writeScene("dyn_good", kGood));
  ASSERT_EQ(s->dynamicObstacles.size(), 3u);
  const auto& walker = s->dynamicObstacles[0];
  EXPECT_EQ(walker.name, "walker");
  EXPECT_EQ(walker.shape, DynamicObstacle::Shape::Cylinder);
  EXPECT_DOUBLE_EQ(walker.radius, 0.25);
  EXPECT_DOUBLE_EQ(walker.height, 1.8);
  EXPECT_LT((walker.centreAt(2.0) - Eigen::Vector3d(3, 1.2, 0.9)).norm(), 1e-12);
  const auto& box = s->dynamicObstacles[1];
  EXPECT_EQ(box.name, "obstacle_1");  // unnamed: its index
  EXPECT_EQ(box.motion.kind, ObstacleMotion::Kind::Waypoints);
  EXPECT_EQ(box.size, Eigen::Vector3d(0.4, 0.3, 0.5));
  EXPECT_LT((box.centreAt(1.25) - Eigen::Vector3d(1, 1.25, 1)).norm(), 1e-12);
  const auto& ball = s->dynamicObstacles[2];
  EXPECT_EQ(ball.motion.kind, ObstacleMotion::Kind::Bounce);
  EXPECT_EQ(ball.motion.boxMax, Eigen::Vector3d(3, 1.5, 1.5));
  // The static map does not hold them: the walker's start is free in the octree.
  EXPECT_EQ(s->primitives.size(), 1u);
}

TEST(DynamicObstacleYaml, SaveRoundTripsByteStably) {
  const std::string dir = test::scratchDir("dyn_roundtrip");
  const ScenePtr s = loadScene(writeScene("dyn_roundtrip_in", kGood));
  saveScene(*s, dir + "/movers.yaml");
  const std::string first = test::readBytes(dir + "/movers.yaml");
  EXPECT_NE(first.find("dynamic_obstacles:"), std::string::npos);
  const ScenePtr again = loadScene(dir + "/movers.yaml");
  ASSERT_EQ(again->dynamicObstacles.size(), s->dynamicObstacles.size());
  for (std::size_t i = 0; i < s->dynamicObstacles.size(); ++i) {
    const auto &a = s->dynamicObstacles[i], &b = again->dynamicObstacles[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_EQ(a.motion.kind, b.motion.kind);
    for (double t : {0.0, 0.77, 3.1, 40.0}) EXPECT_EQ(a.centreAt(t), b.centreAt(t)) << a.name << " t " << t;
  }
  const std::string dir2 = test::scratchDir("dyn_roundtrip2");
  saveScene(*again, dir2 + "/movers.yaml");
  EXPECT_EQ(test::readBytes(dir2 + "/movers.yaml"), first);
}

struct BadCase {
  const char* label;
  const char* body;
  const char* where;  // the key the error must name, after "<file>: "
  const char* what;   // a fragment of the message
};

const BadCase kBad[] = {
    {"unknown_key",
     "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, colour: red, motion: {constant_velocity: "
     "{start: [1, 1, 1], velocity_mps: [0, 0, 0]}}}\n",
     "dynamic_obstacles[0]", "unknown key(s): colour"},
    {"shape_key_of_another_shape",
     "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, height_m: 1, motion: {constant_velocity: "
     "{start: [1, 1, 1], velocity_mps: [0, 0, 0]}}}\n",
     "dynamic_obstacles[0]", "unknown key(s): height_m"},
    {"unknown_motion_key",
     "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {constant_velocity: "
     "{start: [1, 1, 1], velocity: [0, 0, 0]}}}\n",
     "dynamic_obstacles[0].motion.constant_velocity.velocity_mps", "is required"},
    {"negative_radius",
     "dynamic_obstacles:\n  - {shape: sphere, radius_m: -0.2, motion: {constant_velocity: "
     "{start: [1, 1, 1], velocity_mps: [0, 0, 0]}}}\n",
     "dynamic_obstacles[0].radius_m", "must be > 0"},
    {"negative_box_size",
     "dynamic_obstacles:\n  - {shape: box, size_m: [0.2, -0.1, 0.2], motion: {constant_velocity: "
     "{start: [1, 1, 1], velocity_mps: [0, 0, 0]}}}\n",
     "dynamic_obstacles[0].size_m", "must be > 0"},
    {"zero_height",
     "dynamic_obstacles:\n  - {shape: cylinder, radius_m: 0.2, height_m: 0, motion: {constant_velocity: "
     "{start: [1, 1, 1], velocity_mps: [0, 0, 0]}}}\n",
     "dynamic_obstacles[0].height_m", "must be > 0"},
    {"unknown_shape",
     "dynamic_obstacles:\n  - {shape: cone, radius_m: 0.2, motion: {constant_velocity: "
     "{start: [1, 1, 1], velocity_mps: [0, 0, 0]}}}\n",
     "dynamic_obstacles[0].shape", "unknown shape 'cone'"},
    {"non_increasing_times",
     "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {waypoints: [{t_s: 0, position: [1, 1, "
     "1]}, {t_s: 2, position: [2, 1, 1]}, {t_s: 2, position: [3, 1, 1]}]}}\n",
     "dynamic_obstacles[0].motion.waypoints[2].t_s", "strictly increase"},
    {"two_motions",
     "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {constant_velocity: {start: [1, 1, 1], "
     "velocity_mps: [0, 0, 0]}, waypoints: [{t_s: 0, position: [1, 1, 1]}]}}\n",
     "dynamic_obstacles[0].motion", "has both constant_velocity and waypoints"},
    {"no_motion_law", "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {}}\n",
     "dynamic_obstacles[0].motion", "needs exactly one of"},
    {"no_motion", "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2}\n", "dynamic_obstacles[0].motion",
     "is required"},
    {"bounce_box_without_start",
     "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {bounce: {start: [4, 1, 1], "
     "velocity_mps: "
     "[1, 0, 0], box_min: [0, 0, 0], box_max: [2, 2, 2]}}}\n",
     "dynamic_obstacles[0].motion.bounce.box_min", "must contain the start"},
    {"not_a_list", "dynamic_obstacles: {shape: sphere}\n", "dynamic_obstacles", "expected a list"},
    {"duplicate_name",
     "dynamic_obstacles:\n  - {name: a, shape: sphere, radius_m: 0.2, motion: {constant_velocity: {start: "
     "[1, "
     "1, 1], velocity_mps: [0, 0, 0]}}}\n  - {name: a, shape: sphere, radius_m: 0.2, motion: "
     "{constant_velocity: {start: [1, 1, 1], velocity_mps: [0, 0, 0]}}}\n",
     "dynamic_obstacles[1].name", "already used"},
    {"nan_velocity",
     "dynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {constant_velocity: {start: [1, 1, 1], "
     "velocity_mps: [.nan, 0, 0]}}}\n",
     "dynamic_obstacles[0].motion.constant_velocity.velocity_mps", "finite"},
};

TEST(DynamicObstacleYaml, EveryBadInputNamesItsKey) {
  for (const BadCase& c : kBad) {
    const std::string path = writeScene(std::string("dyn_bad_") + c.label, c.body);
    try {
      loadScene(path);
      ADD_FAILURE() << c.label << ": loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), path + ": " + c.where) << c.label << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.what), std::string::npos) << c.label << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace morphplan
