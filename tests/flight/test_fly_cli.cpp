// `morphplan fly` through the real binary: the output files, exit 1 with fly.json written
// when the goal is not reached, and exit 2 naming the key or option on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "flight_fixture.h"
#include "tests/determinism/cli_runner.h"
#include "tests/factory/files.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;
using testing_cli::runCli;

/** The wall room saved as a scene YAML in `dir`. */
std::string roomYaml(const std::string& dir) {
  const std::string path = dir + "/room_wall.yaml";
  saveScene(*test::flightRoom(true), path);
  return path;
}

std::vector<std::string> flyArgs(const std::string& scene, const std::string& sensor,
                                 const std::string& out) {
  return {"fly",
          "--scene",
          scene,
          "--pipeline",
          test::sourcePath("configs/pipelines/shape_adaptive.yaml"),
          "--controller",
          "geometric",
          "--sensor",
          sensor,
          "--horizon",
          "6",
          "--out",
          out};
}

TEST(FlyCli, NotReachedIsExitOneWithEveryFileWritten) {
  const std::string dir = test::scratchDir("fly_cli_timeout");
  std::vector<std::string> args =
      flyArgs(roomYaml(dir), test::sourcePath("configs/sensors/depth_camera.yaml"), dir + "/out");
  args.insert(args.end(), {"--max-time", "1.0", "--seed", "3"});
  const auto r = runCli(args, dir);
  EXPECT_EQ(r.exitCode, 1) << r.stderrText;
  for (const char* f : {"fly.json", "log.csv", "committed.csv", "map_reveals.csv"})
    EXPECT_TRUE(fs::exists(dir + "/out/" + f)) << f;
  const nlohmann::json j = nlohmann::json::parse(testing_cli::readFile(dir + "/out/fly.json"));
  EXPECT_EQ(j.at("status"), "timeout");
  for (const char* key : {"time_to_goal_s", "path_length_m", "min_true_clearance_m", "collisions", "replans",
                          "safe_stops", "known_fraction", "pipeline", "controller", "sensor", "seed"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j.at("replan_latency_s").contains("p99"));
  EXPECT_TRUE(j.at("map_update_s").contains("p50"));
  EXPECT_EQ(j.at("seed"), 3);
}

TEST(FlyCli, ViewShowsAFlightFolder) {
  const std::string dir = test::scratchDir("fly_cli_view");
  const std::string scene = roomYaml(dir);
  std::vector<std::string> args =
      flyArgs(scene, test::sourcePath("configs/sensors/depth_camera.yaml"), dir + "/out");
  args.insert(args.end(), {"--max-time", "1.0"});
  ASSERT_EQ(runCli(args, dir).exitCode, 1);
  const auto r =
      runCli({"view", "--fly", dir + "/out", "--scene", scene, "--out", dir + "/view.html"}, dir, 60);
  if (r.exitCode == 2 && r.stderrText.find("not built") != std::string::npos)
    GTEST_SKIP() << "viewer bundle not built (viewer/dist)";
  ASSERT_EQ(r.exitCode, 0) << r.stderrText;
  const std::string html = testing_cli::readFile(dir + "/view.html");
  EXPECT_NE(html.find("\"fly\":{\"events\":[{\"name\":\"replan\""), std::string::npos);
  EXPECT_NE(html.find("commit 1 @ 0.1 s (plan)"), std::string::npos);
  // Without --scene the flight cannot be drawn: bad input naming --fly.
  const auto bad = runCli({"view", "--fly", dir + "/out", "--out", dir + "/view2.html"}, dir, 60);
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.stderrText.find("--fly"), std::string::npos) << bad.stderrText;
}

/** Runs fly with a sensor edited by `edit`; expects exit 2 and `needle` in the error line. */
void expectBadSensor(const std::string& name, const std::function<void(YAML::Node&)>& edit,
                     const std::string& needle) {
  const std::string dir = test::scratchDir("fly_cli_" + name);
  const std::string sensor = test::sensorFile(name, edit);
  const auto r = runCli(flyArgs(roomYaml(dir), sensor, dir + "/out"), dir, 60);
  EXPECT_EQ(r.exitCode, 2) << r.stderrText;
  EXPECT_EQ(r.stderrText.rfind("error: ", 0), 0u) << r.stderrText;
  EXPECT_NE(r.stderrText.find(needle), std::string::npos) << r.stderrText;
  EXPECT_FALSE(fs::exists(dir + "/out/fly.json"));
}

TEST(FlyCli, UnknownSensorKeyIsExitTwoNamingIt) {
  expectBadSensor(
      "unknown_key", [](YAML::Node& n) { n["range_noise_typo"] = 0.1; }, "range_noise_typo");
}

TEST(FlyCli, NonPositiveRangeIsExitTwoNamingIt) {
  expectBadSensor(
      "zero_range", [](YAML::Node& n) { n["max_range_m"] = 0.0; }, "max_range_m");
}

TEST(FlyCli, SensorRateAboveTheSimulationRateIsExitTwo) {
  expectBadSensor(
      "fast", [](YAML::Node& n) { n["rate_hz"] = 2000.0; }, "rate_hz");
}

TEST(FlyCli, BadOptionsAreExitTwoNamingThem) {
  const std::string dir = test::scratchDir("fly_cli_options");
  const std::string scene = roomYaml(dir);
  const std::string sensor = test::sourcePath("configs/sensors/depth_camera.yaml");
  struct Case {
    std::vector<std::string> extra;
    std::string needle;
  };
  for (const Case& c : {Case{{"--prior", "some"}, "--prior"}, Case{{"--seed", "-1"}, "--seed"},
                        Case{{"--controller", "no_such"}, "no_such"}, Case{{"--max-time", "0"}, "--max-time"},
                        Case{{"--heading", "sideways"}, "--heading"}}) {
    std::vector<std::string> args = flyArgs(scene, sensor, dir + "/out");
    const auto given = std::find(args.begin(), args.end(), c.extra[0]);
    if (given != args.end())
      *(given + 1) = c.extra[1];  // replace, do not repeat, the option
    else
      args.insert(args.end(), c.extra.begin(), c.extra.end());
    const auto r = runCli(args, dir, 60);
    EXPECT_EQ(r.exitCode, 2) << c.needle << ": " << r.stderrText;
    EXPECT_NE(r.stderrText.find(c.needle), std::string::npos) << r.stderrText;
  }
}

}  // namespace
}  // namespace morphplan
