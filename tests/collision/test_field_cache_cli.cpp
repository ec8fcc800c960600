// The cache through `morphplan plan`: the plan is byte-identical cold, warm and without a
// cache (wall times aside), and a --cache that is a file is one error line and exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "collision_test_util.h"
#include "tests/factory/cli.h"

namespace {

namespace fs = std::filesystem;

using morphplan::test::CliRun;

// Runs `morphplan args` with the user's MORPHPLAN_CACHE_DIR unset, or with `env` set instead.
CliRun runPlan(const std::string& args, const std::string& env = "") {
  return morphplan::test::runCli(MORPHPLAN_CLI_PATH, args,
                                 env.empty() ? "env -u MORPHPLAN_CACHE_DIR" : "env " + env);
}

// The plan JSON without the wall-clock entries ("..._time_s": number).
std::string withoutTimes(const std::string& json) {
  static const std::regex times("\"[a-z_]*time_s\": *[-0-9.eE+]+");
  return std::regex_replace(json, times, "");
}

class PlanCache : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(MORPHPLAN_CLI_PATH)) GTEST_SKIP() << "morphplan not built";
    // One folder per test: ctest runs the tests of this file in parallel.
    dir_ = morphplan::test::scratchDir(std::string("plan_cache_") +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string dir_;
};

TEST_F(PlanCache, PlanIsIdenticalWithAndWithoutTheCache) {
  const std::string scene = morphplan::test::sourcePath("configs/scenes/geb079_demo.yaml");
  // The default pipeline with budgets no loaded machine reaches, so the clock never decides.
  const std::string pipeline =
      morphplan::test::writeUnhurriedPipeline("default.yaml", dir_ + "/default_unhurried.yaml");
  ASSERT_FALSE(pipeline.empty());
  const std::string base = "plan --scene " + scene + " --pipeline " + pipeline + " --seed 3 --out ";
  const std::string cache = dir_ + "/cache";
  ASSERT_EQ(runPlan(base + dir_ + "/none.json").code, 0);
  ASSERT_EQ(runPlan(base + dir_ + "/cold.json --cache " + cache).code, 0);
  ASSERT_TRUE(fs::is_directory(cache));
  ASSERT_FALSE(fs::is_empty(cache));
  // The environment variable names the same folder: this run reads the file the cold one wrote.
  const CliRun warm = runPlan(base + dir_ + "/warm.json", "MORPHPLAN_CACHE_DIR=" + cache);
  ASSERT_EQ(warm.code, 0);
  EXPECT_EQ(warm.err.find("warning"), std::string::npos) << warm.err;
  const std::string none = withoutTimes(morphplan::test::readBytes(dir_ + "/none.json"));
  ASSERT_GT(none.size(), 1000u);
  EXPECT_TRUE(none == withoutTimes(morphplan::test::readBytes(dir_ + "/cold.json")));
  EXPECT_TRUE(none == withoutTimes(morphplan::test::readBytes(dir_ + "/warm.json")));
}

TEST_F(PlanCache, CacheThatIsAFileIsOneErrorLineAndExit2) {
  const std::string file = dir_ + "/plain";
  morphplan::test::writeBytes(file, "x");
  const std::string scene = morphplan::test::sourcePath("configs/scenes/geb079_demo.yaml");
  const std::string pipeline = morphplan::test::sourcePath("configs/pipelines/default.yaml");
  const std::string base = "plan --scene " + scene + " --pipeline " + pipeline + " --out " + dir_ + "/p.json";
  const CliRun r = runPlan(base + " --cache " + file);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: --cache: " + file + " is a file, not a folder\n");
  const CliRun e = runPlan(base, "MORPHPLAN_CACHE_DIR=" + file);
  EXPECT_EQ(e.code, 2);
  EXPECT_EQ(e.err, "error: MORPHPLAN_CACHE_DIR: " + file + " is a file, not a folder\n");
  EXPECT_FALSE(fs::exists(dir_ + "/p.json"));
}

}  // namespace
