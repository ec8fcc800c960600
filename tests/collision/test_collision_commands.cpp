// `morphplan check` and `morphplan bench collision` through the built executable.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "collision_test_util.h"
#include "tests/factory/cli.h"

namespace {

namespace fs = std::filesystem;

using morphplan::test::CliRun;

CliRun run(const std::string& args) {
  return morphplan::test::runCli(MORPHPLAN_CLI_PATH, args);
}

double value(const std::string& out, const std::string& key) {
  std::istringstream in(out);
  std::string k, v;
  while (in >> k >> v)
    if (k == key) return std::stod(v);
  ADD_FAILURE() << "no " << key << " in: " << out;
  return 0.0;
}

class CollisionCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    // tests/collision links only the collision library (libraries.txt), so the executable is
    // built by the full build rather than as this test's dependency.
    if (!fs::exists(MORPHPLAN_CLI_PATH))
      GTEST_SKIP() << "morphplan executable not built: " << MORPHPLAN_CLI_PATH;
  }
};

TEST_F(CollisionCommands, CheckExitCodesFollowTheVerdict) {
  const std::string map = "--scene " + morphplan::test::geb079Path();
  const CliRun open = run("check " + map + " --position 10,0,1.2 --radius 0.15");
  EXPECT_EQ(open.code, 0) << open.out;
  EXPECT_NE(open.out.find("verdict free"), std::string::npos);
  EXPECT_GT(value(open.out, "clearance_m"), 0.2);
  EXPECT_EQ(value(open.out, "sample_points"), 48);

  const CliRun wall = run("check " + map + " --position -2.52,-6.92,1.16 --radius 0.15 --cap-rings 3");
  EXPECT_EQ(wall.code, 1) << wall.out;
  EXPECT_NE(wall.out.find("fcl_collision yes"), std::string::npos);
  EXPECT_LT(value(wall.out, "clearance_m"), 0.0);

  // A position outside the map is bad input (issue: out-of-bounds positions are errors).
  const CliRun out = run("check " + map + " --position 40,0,1.2 --radius 0.15");
  EXPECT_EQ(out.code, 2) << out.out;
}

TEST_F(CollisionCommands, CheckRejectsBadInput) {
  const std::string map = "--scene " + morphplan::test::geb079Path();
  EXPECT_EQ(run("check " + map + " --position 10,0,1.2 --radius 0.3").code, 2);
  EXPECT_EQ(run("check " + map + " --position 10,0,1.2 --radius 0.1").code, 2);
  EXPECT_EQ(run("check " + map + " --position 10,0 --radius 0.15").code, 2);
  EXPECT_EQ(run("check " + map + " --position 10,0,1.2 --radius 0.15 --roll nan").code, 2);
  EXPECT_EQ(run("check --scene /nonexistent.bt --position 10,0,1.2 --radius 0.15").code, 2);
  EXPECT_EQ(run("check " + map + " --position 10,0,1.2 --radius 0.15 --n-theta 2").code, 2);
}

TEST_F(CollisionCommands, PayloadChangesTheCheck) {
  // Just above the floor of the map: the bare ring is free, the hanging payload is not.
  const std::string map = "--scene " + morphplan::test::geb079Path();
  const CliRun bare = run("check " + map + " --position 10,0,0.25 --radius 0.15");
  const CliRun loaded = run("check " + map + " --position 10,0,0.25 --radius 0.15 --payload");
  EXPECT_NE(loaded.out.find("payload yes"), std::string::npos);
  EXPECT_LT(value(loaded.out, "clearance_m"), value(bare.out, "clearance_m"));
}

TEST_F(CollisionCommands, BenchWritesCsvAndMarkdown) {
  const fs::path dir =
      fs::temp_directory_path() / ("morphplan_bench_collision_" + std::to_string(::getpid()));
  const CliRun r = run("bench collision --samples 60 --n-theta 8,16 --n-l 2 --seed 3 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream csv(dir / "collision.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 3);  // header + two resolutions
  EXPECT_TRUE(fs::exists(dir / "collision.md"));
  EXPECT_NE(r.out.find("| 16 | 2 | 48 |"), std::string::npos) << r.out;
  EXPECT_EQ(run("bench collision --samples 10 --n-theta 2 --out " + dir.string()).code, 2);
  EXPECT_EQ(run("bench collision --samples 10 --payload sphere --out " + dir.string()).code, 2);
  fs::remove_all(dir);
}

}  // namespace
