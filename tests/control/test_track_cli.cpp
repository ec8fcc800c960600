// `morphplan track` and `morphplan bench figure8` through the real binary: outputs and exit codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "bench/figure8_bench.h"
#include "core/plan_record.h"
#include "core/robot_model.h"
#include "tests/factory/cli.h"

using namespace morphplan;

namespace {

// One directory per test process: ctest runs this file's tests in parallel processes, which
// must not share stdout.txt (regression: a sanitizer run read another test's output).
const std::string kDir = std::string(MORPHPLAN_BINARY_DIR) + "/test_control_cli_" + std::to_string(getpid());

using morphplan::test::CliRun;

CliRun run(const std::string& args) {
  return morphplan::test::runCli(MORPHPLAN_CLI_PATH, args);
}

std::string writePlan(const std::string& name) {
  std::system(("mkdir -p " + kDir).c_str());
  const RobotModelPtr robot = RobotModel::loadDefault();
  PlanRecord plan;
  plan.status = PlanStatus::Success;
  plan.trajectory = makeFigureEight(0.8, 1, robot->minRadius(), robot->maxRadius(), 1.0);
  const std::string path = kDir + "/" + name;
  std::ofstream(path) << toJson(plan).dump();
  return path;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = kDir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(TrackCli, WritesLogAndPrintsRmse) {
  const std::string plan = writePlan("plan.json");
  const std::string log = kDir + "/log.csv";
  std::remove(log.c_str());
  const CliRun r =
      run("track --trajectory " + plan + " --controller nmpc_enhanced --disturbances " +
          std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/realistic.yaml --seed 3 --out " + log);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto at = r.out.find("rmse_m ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double rmse = std::stod(r.out.substr(at + 7));
  EXPECT_GT(rmse, 0.0);
  EXPECT_LT(rmse, 0.05);
  std::ifstream in(log);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,controller,p_ref_x", 0), 0u) << header;
  for (const char* col : {"r_ref", ",r,", "thrust_4", "f_ext_est_z", "q_ref_w", "v_x"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  // 100 Hz over the trajectory (one row per control step, both ends included).
  const double T = readPlanFile(plan).trajectory.duration();
  EXPECT_NEAR(rows, std::floor(T * 100.0 + 1e-9) + 1, 1.0);
  // Same seed, same output.
  const CliRun again =
      run("track --trajectory " + plan + " --controller nmpc_enhanced --disturbances " +
          std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/realistic.yaml --seed 3 --out " + log);
  EXPECT_EQ(again.out, r.out);
}

TEST(TrackCli, ExitCodes) {
  const std::string plan = writePlan("plan_codes.json");
  const std::string log = kDir + "/codes.csv";
  EXPECT_EQ(run("track --trajectory " + plan + " --controller nope --out " + log).code, 2);
  EXPECT_EQ(run("track --trajectory " + kDir + "/missing.json --controller nmpc --out " + log).code, 2);
  EXPECT_EQ(run("track --trajectory " + plan + " --controller nmpc --disturbances " +
                writeFile("typo.yaml", "wind: {mean_forse_n: [1, 0, 0]}\n") + " --out " + log)
                .code,
            2);
  EXPECT_EQ(run("track --trajectory " + plan + " --controller nmpc --params " +
                writeFile("bad_params.yaml", "horizon: 0\n") + " --out " + log)
                .code,
            2);
  EXPECT_EQ(run("track --trajectory " + plan + " --controller nmpc --seed -4 --out " + log).code, 2);
  EXPECT_EQ(run("track --trajectory " + plan + " --controller geometric --out " + log).code, 0);
  // A lateral push far beyond what the tilt limits of 4 x 8 N can hold: diverges, exit 1.
  EXPECT_EQ(run("track --trajectory " + plan + " --controller nmpc --disturbances " +
                writeFile("storm.yaml", "wind: {mean_force_n: [40, 0, 0]}\n") + " --out " + log)
                .code,
            1);
}

TEST(TrackCli, BadOnboardKeyIsExitTwoNamingTheKey) {
  const std::string plan = writePlan("plan_onboard.json");
  const CliRun r =
      run("track --trajectory " + plan + " --controller nmpc_enhanced --disturbances " +
          writeFile("bad_onboard.yaml", "accelerometer_bias: {random_walk_mps2_per_sqrt_s: -1}\n") +
          " --out " + kDir + "/onboard.csv");
  EXPECT_EQ(r.code, 2);
  const std::string line = r.err.substr(0, r.err.find('\n'));
  EXPECT_EQ(line.rfind("error: ", 0), 0u) << line;
  EXPECT_NE(line.find("accelerometer_bias.random_walk_mps2_per_sqrt_s"), std::string::npos) << line;
}

TEST(BenchFigure8Cli, WritesTablesForEveryController) {
  const std::string out = kDir + "/figure8";
  const CliRun r = run("bench figure8 --speeds 1.0 --laps 1 --out " + out);
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("reduction"), std::string::npos);
  std::ifstream csv(out + "/figure8.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("controller,speed_mps,rmse_m", 0), 0u);
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(run("bench figure8 --speeds 1.0,fast --out " + out).code, 2);
  EXPECT_EQ(run("bench figure8 --laps 0 --out " + out).code, 2);
}
