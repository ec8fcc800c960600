// `plan --timings` and what the plan JSON records of the run: the wall time per stage and the
// start and goal used (docs/CONTRACT.md, "Plan JSON").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/plan_cli/plan_cli_files.h"

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kStages = {"read",     "octree",    "field",        "fcl_tree", "reachability",
                                          "frontend", "optimizer", "verification", "write",    "total"};

using morphplan::test::CliRun;
using morphplan::test::plan_cli::graspScene;
using morphplan::test::plan_cli::run;
using morphplan::test::plan_cli::unhurriedGraspPipeline;
using morphplan::test::plan_cli::workDir;

std::vector<double> vec3(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) v.push_back(std::stod(item));
  return v;
}

TEST(PlanTimings, EveryStageIsPrintedAfterTheStatusAndTheStagesFitInTheTotal) {
  const fs::path out = workDir() / "timed.json";
  const CliRun r = run("plan --scene '" + graspScene() + "' --pipeline '" + unhurriedGraspPipeline() +
                       "' --timings --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  std::stringstream lines(r.out);
  std::vector<std::string> names;
  std::vector<double> values;
  bool statusSeen = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("status ", 0) == 0) statusSeen = true;
    if (line.rfind("timing ", 0) != 0) continue;
    EXPECT_TRUE(statusSeen) << "timing line before the status: " << line;
    std::stringstream words(line.substr(7));
    std::string name;
    double value = -1.0;
    words >> name >> value;
    names.push_back(name);
    values.push_back(value);
  }
  ASSERT_EQ(names.size(), kStages.size()) << r.out;
  double stages = 0.0;
  for (std::size_t i = 0; i < kStages.size(); ++i) {
    EXPECT_EQ(names[i], kStages[i] + "_s");
    EXPECT_TRUE(std::isfinite(values[i]) && values[i] >= 0.0) << names[i] << " " << values[i];
    if (kStages[i] != "total") stages += values[i];
  }
  // The stages are disjoint intervals of the command's run, so they cannot add up to more than it.
  EXPECT_LE(stages, values.back() * (1 + 1e-6) + 1e-6) << r.out;
  EXPECT_GT(values[2], 0.0) << "field";
  EXPECT_GT(values[5], 0.0) << "frontend";

  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("timings")) << j.dump().substr(0, 300);
  for (const std::string& stage : kStages) EXPECT_TRUE(j["timings"][stage + "_time_s"].is_number()) << stage;
  EXPECT_DOUBLE_EQ(j["timings"]["frontend_time_s"].get<double>(),
                   j["metrics"]["frontend_time_s"].get<double>());
  EXPECT_DOUBLE_EQ(j["timings"]["optimizer_time_s"].get<double>(),
                   j["metrics"]["optimizer_time_s"].get<double>());
  // The JSON was written before its own file write ended.
  EXPECT_LE(j["timings"]["total_time_s"].get<double>(), values.back());
}

TEST(PlanTimings, WithoutTheFlagNoTimingLines) {
  const fs::path out = workDir() / "untimed.json";
  const CliRun r = run("plan --scene '" + graspScene() + "' --pipeline '" + unhurriedGraspPipeline() +
                       "' --frontend-only --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("timing "), std::string::npos) << r.out;
}

TEST(PlanTimings, SceneBlockRecordsTheStartAndGoalUsed) {
  const std::string scene = "'" + graspScene() + "'";
  const std::vector<double> start = vec3(run("scene info " + scene + " --field start").out);
  const std::vector<double> goal = vec3(run("scene info " + scene + " --field goal").out);
  ASSERT_EQ(start.size(), 3u);
  ASSERT_EQ(goal.size(), 3u);
  // From the scene, then the same goal given with --goal and a start shifted by 5 cm in x.
  const fs::path fromScene = workDir() / "scene_endpoints.json", given = workDir() / "given_endpoints.json";
  std::ostringstream startText, goalText;
  startText.precision(17);
  goalText.precision(17);
  startText << start[0] + 0.05 << "," << start[1] << "," << start[2];
  goalText << goal[0] << "," << goal[1] << "," << goal[2];
  for (const auto& [path, extra] :
       {std::pair{fromScene, std::string()},
        std::pair{given, " --start " + startText.str() + " --goal " + goalText.str()}}) {
    const CliRun r = run("plan --scene " + scene + " --pipeline '" + unhurriedGraspPipeline() +
                         "' --frontend-only --out '" + path.string() + "'" + extra);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  std::ifstream a(fromScene), b(given);
  const nlohmann::json ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(ja["scene"]["start"]["position"][k].get<double>(), start[k], 1e-9);
    EXPECT_NEAR(ja["scene"]["goal"]["position"][k].get<double>(), goal[k], 1e-9);
    EXPECT_NEAR(jb["scene"]["start"]["position"][k].get<double>(), start[k] + (k == 0 ? 0.05 : 0.0), 1e-9);
    EXPECT_NEAR(jb["scene"]["goal"]["position"][k].get<double>(), goal[k], 1e-9);
  }
  // Post-grasp: the radius is held at the pipeline's fixed radius, at both ends.
  const double fixed = ja["pipeline"]["fixed_radius_m"].get<double>();
  for (const nlohmann::json* j : {&ja, &jb})
    for (const char* end : {"start", "goal"})
      EXPECT_DOUBLE_EQ((*j)["scene"][end]["radius"].get<double>(), fixed);
  // The front-end path begins and ends where the record says.
  const auto& wps = ja["frontend"]["waypoints"];
  ASSERT_GE(wps.size(), 2u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(wps.front()[k + 1].get<double>(), start[k], 1e-6);
    EXPECT_NEAR(wps.back()[k + 1].get<double>(), goal[k], 1e-6);
  }
}

}  // namespace
