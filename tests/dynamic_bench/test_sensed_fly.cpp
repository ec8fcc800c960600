// `morphplan fly` with sensed moving obstacles (issue 17 item 3) through the real binary: a
// corridor crossed by a moving cylinder, flown on the full static prior with the depth camera,
// reaches the goal with no true collision and a `sensed_obstacles` block whose tracks came from the sensor,
// leaves no ghost wall (no voxel revealed: with the static map fully known, any reveal is a moving return
// that was inserted as static), writes the same bytes twice, and rejects bad settings with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/determinism/cli_runner.h"
#include "tests/factory/files.h"

namespace morphplan {
namespace {

using testing_cli::readFile;
using testing_cli::runCli;

/** A corridor (9 x 4 x 3 m, start (1, 2, 1.5), goal (8, 2, 1.5)) crossed at x = 4.5 by a
 *  cylinder at a constant 0.7 m/s, written into `dir`; returns its path. The constant-velocity
 *  case is the one the tracker's model holds for (the `crossing` preset's obstacles bounce:
 *  its sensed figures are in docs/BENCHMARKS.md, "Sensed moving obstacles in `fly`"). */
std::string crossingScene(const std::string& dir) {
  const std::string path = dir + "/cv_crossing.yaml";
  std::ofstream(path) << R"(name: cv_crossing
map:
  resolution: 0.1
  primitives:
    - {type: box, centre: [0.2, 0.2, 0.2], size: [0.2, 0.2, 0.2]}
bounds: {min: [0, 0, 0], max: [9, 4, 3]}
start: {position: [1, 2, 1.5], radius: 0.211}
goal: {position: [8, 2, 1.5], radius: 0.211}
dynamic_obstacles:
  - name: crosser
    shape: cylinder
    radius_m: 0.3
    height_m: 1.5
    motion: {constant_velocity: {start: [4.5, 0.2, 1.5], velocity_mps: [0, 0.7, 0]}}
)";
  return path;
}

std::vector<std::string> flyArgs(const std::string& scene, const std::string& out) {
  return {"fly",
          "--scene",
          scene,
          "--pipeline",
          test::sourcePath("configs/pipelines/shape_adaptive.yaml"),
          "--controller",
          "geometric",
          "--sensor",
          test::sourcePath("configs/sensors/depth_camera.yaml"),
          "--prior",
          "full",
          "--max-time",
          "30",
          "--out",
          out};
}

TEST(SensedFly, CrossingFlightHasNoTrueCollisionNoGhostWallAndIsDeterministic) {
  const std::string dir = test::scratchDir("sensed_fly");
  const std::string scene = crossingScene(dir);
  const auto a = runCli(flyArgs(scene, dir + "/a"), dir);
  ASSERT_NE(a.exitCode, 2) << a.stderrText;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir + "/a/fly.json"));
  EXPECT_EQ(j.at("collisions"), 0) << j.dump(2);
  EXPECT_EQ(j.at("status"), "goal_reached") << j.dump(2);
  ASSERT_TRUE(j.contains("sensed_obstacles")) << j.dump(2);
  const nlohmann::json& s = j.at("sensed_obstacles");
  EXPECT_EQ(s.at("motion"), "sensed");
  EXPECT_GT(s.at("obstacles").get<int>(), 0);
  EXPECT_GT(s.at("moving_returns").get<long>(), 0);
  EXPECT_GT(s.at("tracks").get<int>(), 0);
  EXPECT_GT(s.at("unsafe_by_prediction").get<int>(), 0);  // the predictions did cut the plans
  EXPECT_GT(s.at("prediction_error_m").at("samples").get<long>(), 0);
  for (const char* k : {"mean", "p95", "max"}) EXPECT_TRUE(s.at("prediction_error_m").contains(k)) << k;
  EXPECT_TRUE(s.contains("wrong_fraction"));
  // No ghost wall: the header line only.
  const std::string reveals = readFile(dir + "/a/map_reveals.csv");
  EXPECT_EQ(std::count(reveals.begin(), reveals.end(), '\n'), 1) << reveals.substr(0, 400);
  // Determinism: the same seed writes the same simulated-time files.
  const auto b = runCli(flyArgs(scene, dir + "/b"), dir);
  EXPECT_EQ(b.exitCode, a.exitCode);
  for (const char* f : {"log.csv", "committed.csv"})
    EXPECT_TRUE(readFile(dir + "/a/" + f) == readFile(dir + "/b/" + f)) << f;
}

TEST(SensedFly, BadMovingObstacleSettingsAreExitTwo) {
  const std::string dir = test::scratchDir("sensed_fly_bad");
  const std::string scene = crossingScene(dir);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--inflation-growth", "-0.5"}, "--inflation-growth"},
      {{"--prediction-horizon", "0"}, "--prediction-horizon"},
      {{"--sensed-motion", "--known-motion"}, "--sensed-motion"},
  };
  for (const auto& [extra, option] : cases) {
    std::vector<std::string> args = flyArgs(scene, dir + "/out");
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runCli(args, dir);
    EXPECT_EQ(r.exitCode, 2) << option << ": " << r.stderrText;
    EXPECT_EQ(r.stderrText.rfind("error: " + option + ":", 0), 0u) << r.stderrText;
  }
}

}  // namespace
}  // namespace morphplan
