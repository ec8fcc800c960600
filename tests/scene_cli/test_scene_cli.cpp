// `morphplan scene generate|info` run as a real process: exit codes, outputs and the one-line
// `error: <where>: <what>` messages of the contract.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/factory/cli.h"
#include "tests/factory/files.h"

namespace {

namespace fs = std::filesystem;

using morphplan::test::CliRun;

std::string slurp(const fs::path& p) {
  return morphplan::test::readBytes(p.string());
}

fs::path scratch(const std::string& name) {
  return morphplan::test::scratchDir("cli_" + name);
}

CliRun run(const std::string& args) {
  return morphplan::test::runCli(MORPHPLAN_CLI_PATH, args);
}

// The contract's bad-input form: exactly one line "error: <where>: <what>".
void expectOneLineError(const CliRun& r, const std::string& prefix) {
  const std::string problem = morphplan::test::oneLineErrorProblem(r, prefix);
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(SceneCli, GenerateWritesYamlAndBtAndIsByteStable) {
  const fs::path a = scratch("gen_a") / "new" / "dir", b = scratch("gen_b");
  for (const char* preset : {"narrow_gaps", "grasp_transport", "pillars"}) {
    const CliRun ra =
        run(std::string("scene generate --preset ") + preset + " --seed 4 --out '" + a.string() + "'");
    ASSERT_EQ(ra.code, 0) << ra.err;
    const CliRun rb =
        run(std::string("scene generate --preset ") + preset + " --seed 4 --out '" + b.string() + "'");
    ASSERT_EQ(rb.code, 0) << rb.err;
    for (const char* ext : {".yaml", ".bt"}) {
      const std::string fa = slurp(a / (std::string(preset) + ext)),
                        fb = slurp(b / (std::string(preset) + ext));
      EXPECT_FALSE(fa.empty()) << preset << ext;
      EXPECT_EQ(fa, fb) << preset << ext;
    }
  }
  EXPECT_FALSE(fs::exists(a / "narrow_gaps.yaml.tmp"));
}

TEST(SceneCli, InfoSummaryAndFields) {
  const fs::path dir = scratch("info");
  ASSERT_EQ(run("scene generate --preset narrow_gaps --seed 1 --out '" + dir.string() + "'").code, 0);
  const std::string yaml = "'" + (dir / "narrow_gaps.yaml").string() + "'";
  const CliRun info = run("scene info " + yaml);
  ASSERT_EQ(info.code, 0) << info.err;
  for (const char* key : {"name: narrow_gaps", "resolution: 0.1", "bounds_min: 0,0,0", "bounds_max: 40,10,4",
                          "start: 1,5,1.5", "goal: 39,5,1.5", "occupied: ", "payload: none"})
    EXPECT_NE(info.out.find(key), std::string::npos) << key << "\n" << info.out;
  EXPECT_EQ(run("scene info " + yaml + " --field start").out, "1,5,1.5\n");
  EXPECT_EQ(run("scene info " + yaml + " --field goal").out, "39,5,1.5\n");
  EXPECT_EQ(run("scene info " + yaml + " --field bounds_max").out, "40,10,4\n");
  EXPECT_EQ(run("scene info " + yaml + " --field resolution").out, "0.1\n");
  const CliRun occ = run("scene info " + yaml + " --field occupied");
  EXPECT_GT(std::stol(occ.out), 1000);
  // The real map: OctoMap's leaf count.
  const std::string geb = std::string(MORPHPLAN_SOURCE_DIR) + "/configs/maps/geb079.bt";
  const CliRun g = run("scene info '" + geb + "' --field occupied");
  EXPECT_EQ(g.code, 0);
  EXPECT_EQ(g.out, "143729\n");
  EXPECT_TRUE(g.err.empty()) << g.err;  // no OctoMap chatter on stderr
  const CliRun demo = run("scene info '" + std::string(MORPHPLAN_SOURCE_DIR) +
                          "/configs/scenes/geb079_demo.yaml' --field start");
  EXPECT_EQ(demo.code, 0) << demo.err;
  EXPECT_EQ(demo.out, "1.6,3,1.2\n");
  // grasp_transport reports its payload and grasp radius.
  ASSERT_EQ(run("scene generate --preset grasp_transport --seed 1 --out '" + dir.string() + "'").code, 0);
  const CliRun gt = run("scene info '" + (dir / "grasp_transport.yaml").string() + "'");
  EXPECT_NE(gt.out.find("payload: box size 0.2,0.2,0.4 mass_kg 0.16"), std::string::npos) << gt.out;
  EXPECT_NE(gt.out.find("grasp_radius_m: 0.15"), std::string::npos) << gt.out;
}

TEST(SceneCli, BadInputExitsTwoWithOneLine) {
  const fs::path dir = scratch("bad");
  expectOneLineError(run("scene generate --preset maze --seed 1 --out '" + dir.string() + "'"),
                     "--preset: unknown preset 'maze'");
  expectOneLineError(run("scene generate --preset narrow_gaps --seed -3 --out '" + dir.string() + "'"),
                     "--seed");
  expectOneLineError(run("scene generate --preset narrow_gaps --seed 1x --out '" + dir.string() + "'"),
                     "--seed");
  expectOneLineError(
      run("scene generate --preset narrow_gaps --seed 1 --length -5 --out '" + dir.string() + "'"),
      "--length");
  expectOneLineError(
      run("scene generate --preset pillars --seed 1 --length nan --out '" + dir.string() + "'"), "");
  expectOneLineError(run("scene generate --preset narrow_gaps --seed 1"), "");  // --out missing
  // An output "directory" that is a file.
  std::ofstream(dir / "file.txt") << "x";
  expectOneLineError(
      run("scene generate --preset narrow_gaps --seed 1 --out '" + (dir / "file.txt").string() + "'"),
      (dir / "file.txt").string());
  const std::string missing = (dir / "missing.yaml").string();
  expectOneLineError(run("scene info '" + missing + "'"), missing + ": file not found");
  std::ofstream(dir / "broken.yaml") << "name: [x\n";
  expectOneLineError(run("scene info '" + (dir / "broken.yaml").string() + "'"),
                     (dir / "broken.yaml").string() + ": malformed YAML");
  std::ofstream(dir / "corrupt.bt", std::ios::binary)
      << "# Octomap OcTree binary file\nid OcTree\nsize 99\nres 0.1\ndata\n"
      << std::string(64, '\xff');
  expectOneLineError(run("scene info '" + (dir / "corrupt.bt").string() + "'"),
                     (dir / "corrupt.bt").string() + ": corrupt");
  const std::string geb = std::string(MORPHPLAN_SOURCE_DIR) + "/configs/maps/geb079.bt";
  expectOneLineError(run("scene info '" + geb + "' --field start"), geb + ": has no start");
  expectOneLineError(run("scene info '" + geb + "' --field colour"), "");
}

TEST(SceneCli, InfoListsMovingObstacles) {
  const fs::path dir = scratch("info_dynamic");
  std::ofstream(dir / "m.yaml")
      << "name: m\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\n"
         "bounds: {min: [0,0,0], max: [6,4,3]}\ndynamic_obstacles:\n"
         "  - {name: walker, shape: cylinder, radius_m: 0.25, height_m: 1.8, motion: {constant_velocity: "
         "{start: [2,1,0.9], velocity_mps: [0,0.6,0.8]}}}\n"
         "  - {shape: sphere, radius_m: 0.3, motion: {waypoints: [{t_s: 0, position: [4,1,1]}, {t_s: 2, "
         "position: [4,3,1]}]}}\n";
  const CliRun r = run("scene info '" + (dir / "m.yaml").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* line :
       {"dynamic_obstacles: 2\n",
        "  walker: cylinder bounding_radius_m 0.9340770846134703 constant_velocity start 2,1,0.9 "
        "max_speed_mps 1\n",
        "  obstacle_1: sphere bounding_radius_m 0.3 waypoints start 4,1,1 max_speed_mps 1\n"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  // A static scene says it has none.
  ASSERT_EQ(run("scene generate --preset pillars --seed 1 --length 6 --out '" + dir.string() + "'").code, 0);
  EXPECT_NE(run("scene info '" + (dir / "pillars.yaml").string() + "'").out.find("dynamic_obstacles: 0\n"),
            std::string::npos);
}

}  // namespace
