// Same seed, same output: the real binary run twice must give the same bytes, apart from the
// wall-clock fields (`*_time_s`), which are stripped before comparing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pipeline/builtin_plugins.h"
#include "tests/determinism/cli_runner.h"
#include "tests/factory/files.h"

namespace {

using namespace morphplan::testing_cli;
using nlohmann::json;

const char* kBoxRoom = R"(name: box_room
map:
  resolution: 0.1
  primitives:
    - {type: box, centre: [3.0, 2.0, 1.5], size: [0.6, 0.6, 3.0]}
    - {type: box, centre: [1.8, 1.0, 1.5], size: [0.4, 0.4, 3.0]}
bounds: {min: [0, 0, 0], max: [6, 4, 3]}
start: {position: [0.8, 2.0, 1.5]}
goal: {position: [5.2, 2.0, 1.5]}
)";

bool isTimingKey(const std::string& k) {
  const std::string suffix = "_time_s";
  return k.size() >= suffix.size() && k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/** Removes every object member named `*_time_s` (wall_time_s included), recursively. */
void stripTiming(json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      if (isTimingKey(it.key())) {
        it = j.erase(it);
      } else {
        stripTiming(*it);
        ++it;
      }
    }
  } else if (j.is_array()) {
    for (auto& e : j) stripTiming(e);
  }
}

json readPlanStripped(const fs::path& path) {
  json j = json::parse(readFile(path));
  stripTiming(j);
  return j;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/** Copies a shipped pipeline with generous budgets: a stage that stops on the clock gives a
 *  timing-dependent answer by design, so determinism is checked where work, not time, ends it. */
void writeGenerousPipeline(const std::string& shippedName, const fs::path& out) {
  ASSERT_FALSE(morphplan::test::writeUnhurriedPipeline(shippedName, out.string()).empty())
      << shippedName << " has no time_budget_s line";
}

/** Plans twice with the same seed and expects the same JSON minus timing; returns the first. */
json expectSamePlanTwice(const fs::path& dir, const std::vector<std::string>& args) {
  json first;
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / ("plan" + std::to_string(k) + ".json");
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", out.string()});
    const RunResult r = runCli(a, dir);
    EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 1) << "exit " << r.exitCode << ": " << r.stderrText;
    if (!fs::exists(out)) {
      ADD_FAILURE() << "no plan written: " << r.stderrText;
      return json();
    }
    json j = readPlanStripped(out);
    if (k == 0) {
      first = j;
    } else if (j != first) {
      // Name the first differing top-level key so a failure says where determinism broke.
      std::string where;
      for (auto it = first.begin(); it != first.end(); ++it)
        if (!j.contains(it.key()) || j[it.key()] != *it) {
          where = it.key();
          break;
        }
      ADD_FAILURE() << "plans differ (first at key '" << where << "')";
    }
  }
  return first;
}

TEST(Determinism, PlanSameSeedSameJson) {
  const fs::path dir = scratchDir("plan");
  if (!commandExists({"plan"}, dir)) GTEST_SKIP() << "plan command not available yet";
  writeText(dir / "box_room.yaml", kBoxRoom);
  const json plan = expectSamePlanTwice(
      dir, {"plan", "--scene", (dir / "box_room.yaml").string(), "--pipeline",
            std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/default.yaml", "--seed", "11"});
  ASSERT_TRUE(plan.is_object());
  EXPECT_EQ(plan.value("status", ""), "success");
  // The comparison would be vacuous without the trajectory itself.
  ASSERT_TRUE(plan.contains("trajectory"));
  EXPECT_FALSE(plan["trajectory"]["pieces"].empty());
}

TEST(Determinism, PlanOnGeneratedSceneSameSeedSameJson) {
  const fs::path dir = scratchDir("plan_generated");
  if (!commandExists({"plan"}, dir) || !commandExists({"scene", "generate"}, dir))
    GTEST_SKIP() << "plan or scene generate not available yet";
  const RunResult g = runCli({"scene", "generate", "--preset", "narrow_gaps", "--seed", "4", "--length", "20",
                              "--out", (dir / "scene").string()},
                             dir);
  ASSERT_EQ(g.exitCode, 0) << g.stderrText;
  writeGenerousPipeline("shape_adaptive.yaml", dir / "pipeline.yaml");
  const json plan =
      expectSamePlanTwice(dir, {"plan", "--scene", (dir / "scene" / "narrow_gaps.yaml").string(),
                                "--pipeline", (dir / "pipeline.yaml").string(), "--seed", "4"});
  ASSERT_TRUE(plan.is_object());
  EXPECT_TRUE(plan.contains("frontend"));
  EXPECT_NE(plan.value("status", ""), "timeout")
      << "a timeout is timing-dependent: the comparison proves nothing";
}

// The shipped pipeline exactly as installed (kinodynamic A*, its own 1 s front-end and 0.5 s
// optimizer budgets): the A* ends on its search, the optimizer
// stops on its tolerance or iteration cap, never on the clock, so even without generous
// budgets the same seed gives the same bytes.
TEST(Determinism, PlanWithTheShippedPipelineAsIsSameSeedSameJson) {
  const fs::path dir = scratchDir("plan_shipped");
  if (!commandExists({"plan"}, dir) || !commandExists({"scene", "generate"}, dir))
    GTEST_SKIP() << "plan or scene generate not available yet";
  const RunResult g = runCli({"scene", "generate", "--preset", "narrow_gaps", "--seed", "2", "--length", "20",
                              "--out", (dir / "scene").string()},
                             dir);
  ASSERT_EQ(g.exitCode, 0) << g.stderrText;
  const json plan = expectSamePlanTwice(
      dir, {"plan", "--scene", (dir / "scene" / "narrow_gaps.yaml").string(), "--pipeline",
            std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/shape_adaptive.yaml", "--seed", "2"});
  ASSERT_TRUE(plan.is_object());
  EXPECT_EQ(plan.value("status", ""), "success") << plan.value("message", "");
  ASSERT_TRUE(plan.contains("trajectory"));
  EXPECT_FALSE(plan["trajectory"]["pieces"].empty());
}

// Every registered front-end, alone (--frontend-only), with the same seed twice. The OMPL
// planners are anytime: they stop on `max_state_checks` (a work budget) well before the
// generous time budget, which is what makes them reproducible.
std::string frontEndPipeline(const std::string& type) {
  const bool ompl = type.rfind("ompl_", 0) == 0;
  return "name: determinism\nmode: adaptive\n"
         "limits: {max_vel: 2.0, max_acc: 3.0, max_radius_rate: 0.3, max_radius_acc: 1.0}\n"
         "safety_margin_m: 0.05\nbody: {n_theta: 16, n_l: 2}\n"
         "time_budget_s: {frontend: 5.0, optimizer: 1.0, total: 10.0}\n"
         "frontend:\n  type: " +
         type + "\n  params: " + (ompl ? "{max_state_checks: 4000}" : "{}") +
         "\n"
         "optimizer: {type: minco_shape_adaptive, params: {}}\n";
}

class FrontEndDeterminism : public ::testing::TestWithParam<std::string> {};

TEST_P(FrontEndDeterminism, FrontEndOnlySameSeedSameJson) {
  const fs::path dir = scratchDir("frontend_" + GetParam());
  if (!commandExists({"plan"}, dir)) GTEST_SKIP() << "plan command not available yet";
  writeText(dir / "box_room.yaml", kBoxRoom);
  writeText(dir / "pipeline.yaml", frontEndPipeline(GetParam()));
  const json plan =
      expectSamePlanTwice(dir, {"plan", "--scene", (dir / "box_room.yaml").string(), "--pipeline",
                                (dir / "pipeline.yaml").string(), "--frontend-only", "--seed", "5"});
  ASSERT_TRUE(plan.is_object());
  ASSERT_TRUE(plan.contains("frontend"));
  EXPECT_EQ(plan["frontend"].value("name", ""), GetParam());
}

std::vector<std::string> frontEnds() {
  return morphplan::makeBuiltinRegistry().frontEndNames();
}

INSTANTIATE_TEST_SUITE_P(Registered, FrontEndDeterminism, ::testing::ValuesIn(frontEnds()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

class GenerateDeterminism : public ::testing::TestWithParam<std::string> {};

TEST_P(GenerateDeterminism, SameSeedSameBytes) {
  const fs::path dir = scratchDir("generate_" + GetParam());
  if (!commandExists({"scene", "generate"}, dir)) GTEST_SKIP() << "scene generate not available yet";
  const std::string preset = GetParam();
  auto generate = [&](const std::string& seed, const std::string& sub) {
    const RunResult r =
        runCli({"scene", "generate", "--preset", preset, "--seed", seed, "--out", (dir / sub).string()}, dir);
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
  };
  generate("9", "a");
  generate("9", "b");
  generate("10", "c");
  for (const char* ext : {".yaml", ".bt"}) {
    const std::string a = readFile(dir / "a" / (preset + ext));
    const std::string b = readFile(dir / "b" / (preset + ext));
    const std::string c = readFile(dir / "c" / (preset + ext));
    ASSERT_FALSE(a.empty()) << preset << ext << " not written";
    EXPECT_TRUE(a == b) << preset << ext << " differs between two runs with seed 9";
    if (std::string(ext) == ".yaml") {
      EXPECT_NE(a, c) << "seed has no effect on " << preset << ext;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, GenerateDeterminism,
                         ::testing::Values("narrow_gaps", "grasp_transport", "pillars"));

TEST(Determinism, BenchTable1SameSeedSameCsv) {
  const fs::path dir = scratchDir("table1");
  if (!commandExists({"bench", "table1"}, dir)) GTEST_SKIP() << "bench table1 not available yet";
  fs::create_directories(dir / "pipelines");
  for (const char* p : {"shape_adaptive.yaml", "max_size.yaml", "min_size.yaml"})
    writeGenerousPipeline(p, dir / "pipelines" / p);
  for (const char* sub : {"a", "b"}) {
    const RunResult r = runCli({"bench", "table1", "--runs", "3", "--seed", "2", "--pipelines",
                                (dir / "pipelines").string(), "--out", (dir / sub).string()},
                               dir, 900);
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
  }
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(dir / "a")) {
    if (entry.path().extension() != ".csv") continue;
    const std::string a = stripTimingColumns(readFile(entry.path()));
    const std::string b = stripTimingColumns(readFile(dir / "b" / entry.path().filename()));
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << entry.path().filename() << " differs between two runs with seed 2";
    EXPECT_EQ(a.find(",timeout,"), std::string::npos) << "a run timed out: the comparison proves nothing";
    ++compared;
  }
  EXPECT_GT(compared, 0) << "bench table1 wrote no CSV";
}

}  // namespace
