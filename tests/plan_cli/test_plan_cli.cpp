// `morphplan plan` exit codes and outputs (docs/CONTRACT.md): 0 success, 1 no verified solution
// (JSON still written), 2 bad input (one error line, no output file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/plan_cli/plan_cli_files.h"

namespace {

namespace fs = std::filesystem;

const std::string kPipelines = std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/";

using morphplan::test::CliRun;
using morphplan::test::plan_cli::graspScene;
using morphplan::test::plan_cli::run;
using morphplan::test::plan_cli::unhurriedGraspPipeline;
using morphplan::test::plan_cli::workDir;

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(PlanCli, SuccessWritesAVerifiedPlanAndCsv) {
  const fs::path out = workDir() / "ok.json", csv = workDir() / "ok.csv";
  fs::remove(out);
  const CliRun r = run("plan --scene '" + graspScene() + "' --pipeline '" + unhurriedGraspPipeline() +
                       "' --out '" + out.string() + "' --csv '" + csv.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = readJson(out);
  EXPECT_EQ(j["status"], "success");
  EXPECT_FALSE(j["trajectory"]["pieces"].empty());
  EXPECT_FALSE(j["trajectory"]["samples"]["t"].empty());
  for (const char* key :
       {"pce", "rce", "sorr", "time_cost", "total_cost", "energy_kj", "duration_s", "min_clearance_m",
        "max_speed", "max_acc", "frontend_time_s", "optimizer_time_s", "verify_time_s"})
    EXPECT_TRUE(j["metrics"].contains(key)) << key;
  EXPECT_EQ(j["pipeline"]["mode"], "fixed");
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,x,y,z", 0), 0u);
}

TEST(PlanCli, FrontendOnlyWritesTheFrontEndPath) {
  const fs::path out = workDir() / "fe.json";
  const CliRun r = run("plan --scene '" + graspScene() + "' --pipeline '" + unhurriedGraspPipeline() +
                       "' --frontend-only --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = readJson(out);
  EXPECT_EQ(j["status"], "success");
  EXPECT_GE(j["frontend"]["waypoints"].size(), 2u);
  EXPECT_TRUE(j["trajectory"]["pieces"].empty());
}

TEST(PlanCli, NoSolutionExitsOneAndStillWritesTheStatus) {
  const fs::path out = workDir() / "fail.json";
  fs::remove(out);
  // The start lies inside the dividing wall.
  const CliRun r = run("plan --scene '" + graspScene() + "' --pipeline '" + kPipelines +
                       "grasp_transport.yaml' --start 4.0,0.3,1.5 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 1) << r.err;
  const auto j = readJson(out);
  EXPECT_NE(j["status"], "success");
  EXPECT_TRUE(j["trajectory"]["pieces"].empty());
}

TEST(PlanCli, BadInputExitsTwoWithOneErrorLineAndNoOutput) {
  const fs::path out = workDir() / "bad.json";
  fs::remove(out);
  const std::string pipeline = " --pipeline '" + kPipelines + "grasp_transport.yaml'";
  const std::string cases[] = {
      "plan --scene /nonexistent.yaml" + pipeline + " --out '" + out.string() + "'",
      "plan --scene '" + graspScene() + "' --pipeline /nonexistent.yaml --out '" + out.string() + "'",
      "plan --scene '" + graspScene() + "'" + pipeline + " --start 1,2 --out '" + out.string() + "'",
      "plan --scene '" + graspScene() + "'" + pipeline + " --goal 100,0,1 --out '" + out.string() + "'",
      "plan --scene '" + graspScene() + "'" + pipeline + " --frontend nosuch --out '" + out.string() + "'",
      "plan --scene '" + graspScene() + "'" + pipeline + " --seed -3 --out '" + out.string() + "'",
      "plan --scene '" + graspScene() + "'" + pipeline + " --out /nonexistent_dir/x.json",
      "plan --scene '" + graspScene() + "'" + pipeline + " --robot /x.urdf --out '" + out.string() + "'",
  };
  for (const auto& c : cases) {
    const CliRun r = run(c);
    EXPECT_EQ(r.code, 2) << c << "\n" << r.err;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << c;
    EXPECT_FALSE(fs::exists(out)) << c;
  }
}

TEST(PlanCli, UnknownOptimizerParameterIsBadInput) {
  const fs::path pipeline = workDir() / "typo.yaml", out = workDir() / "typo.json";
  fs::remove(out);
  std::ifstream in(kPipelines + "grasp_transport.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string key = "    samples_per_piece:";
  text.replace(text.find(key), key.size(), "    samples_per_pice:");
  std::ofstream(pipeline) << text;
  const CliRun r = run("plan --scene '" + graspScene() + "' --pipeline '" + pipeline.string() + "' --out '" +
                       out.string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("samples_per_pice"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

/** An enclosed room (hollow box) around the goal, as a scene YAML in the work directory. */
std::string enclosedGoalScene() {
  const fs::path path = workDir() / "enclosed_goal.yaml";
  std::ofstream out(path);
  out << "name: enclosed_goal\nmap:\n  resolution: 0.05\n  primitives:\n"
         "    - {type: box, centre: [5.6, 0, 1], size: [0.1, 1.3, 1.3]}\n"
         "    - {type: box, centre: [4.4, 0, 1], size: [0.1, 1.3, 1.3]}\n"
         "    - {type: box, centre: [5, 0.6, 1], size: [1.3, 0.1, 1.3]}\n"
         "    - {type: box, centre: [5, -0.6, 1], size: [1.3, 0.1, 1.3]}\n"
         "    - {type: box, centre: [5, 0, 1.6], size: [1.3, 1.3, 0.1]}\n"
         "    - {type: box, centre: [5, 0, 0.4], size: [1.3, 1.3, 0.1]}\n"
         "bounds: {min: [0, -3, 0], max: [6, 3, 2]}\n"
         "start: {position: [1.0, 0, 1.0]}\ngoal: {position: [5.0, 0, 1.0]}\n";
  return path.string();
}

TEST(PlanCli, EnclosedGoalIsUnreachableWithExitOne) {
  const std::string scene = enclosedGoalScene();
  for (const char* pipeline : {"shape_adaptive.yaml", "ompl_rrtconnect.yaml"}) {
    for (const char* extra : {"", " --frontend-only"}) {
      const fs::path out = workDir() / "unreachable.json";
      fs::remove(out);
      const CliRun r = run("plan --scene '" + scene + "' --pipeline '" + kPipelines + pipeline + "' --out '" +
                           out.string() + "'" + extra);
      EXPECT_EQ(r.code, 1) << pipeline << extra << ": " << r.err;
      EXPECT_NE(r.err.find("status unreachable"), std::string::npos) << r.err;
      const auto j = readJson(out);
      EXPECT_EQ(j["status"], "unreachable") << pipeline << extra;
      EXPECT_NE(j["message"].get<std::string>().find("the goal (5.00, 0.00, 1.00)"), std::string::npos)
          << j["message"];
      EXPECT_TRUE(j["metrics"].contains("reachability_time_s"));
    }
  }
  // A start outside the bounds is still bad input (exit 2), checked before reachability.
  const CliRun bad =
      run("plan --scene '" + scene + "' --pipeline '" + kPipelines +
          "shape_adaptive.yaml' --start 9,0,1 --out '" + (workDir() / "bad.json").string() + "'");
  EXPECT_EQ(bad.code, 2) << bad.err;
}

}  // namespace
