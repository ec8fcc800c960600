// No false `unreachable` on the scene presets: over many seeds of each preset at its small test
// size, whenever the pre-check says unreachable the planners (run without the pre-check) must
// find no verified plan. Only the distance field is built per seed; the planners run only on the
// seeds the check rejects.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "pipeline/reachability_precheck.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan {
namespace {

struct PresetCase {
  std::string preset;
  std::vector<std::string> pipelines;
  int seeds;
};

/** grasp_transport has one size (0.02 m voxels, ~12 M of them, seconds per seed): one seed here. */
const PresetCase kCases[] = {
    {"narrow_gaps", {"shape_adaptive.yaml", "max_size.yaml"}, 200},
    {"pillars", {"shape_adaptive.yaml", "max_size.yaml"}, 200},
    {"grasp_transport", {"grasp_transport.yaml"}, 1},
};

/** The query of `pipeline` on `scene`, with the distance field only (what the check reads). */
PlanningProblem fieldOnlyProblem(const ScenePtr& scene, const PipelineConfig& pipeline) {
  PlanningProblem pb;
  pb.scene = scene;
  pb.robot = test::testRobot();
  pb.startPosition = scene->start->position;
  pb.goalPosition = scene->goal->position;
  pb.radiusMode = pipeline.radiusMode;
  pb.fixedRadius = pipeline.fixedRadius;
  pb.collision.field = DistanceField::fromScene(*scene, pipeline.fieldMaxDistance, pipeline.fieldMethod);
  return pb;
}

class PresetReachability : public ::testing::TestWithParam<PresetCase> {};

TEST_P(PresetReachability, NoFalseUnreachable) {
  const PresetCase& c = GetParam();
  const PluginRegistry registry = makeBuiltinRegistry();
  std::vector<PipelineConfig> pipelines;
  for (const std::string& file : c.pipelines) pipelines.push_back(test::shippedPipeline(file));
  int unreachable = 0;
  for (int seed = 1; seed <= c.seeds; ++seed) {
    const auto scene = std::make_shared<const Scene>(
        generateScene(c.preset, static_cast<std::uint64_t>(seed), test::smallPresetOptions(c.preset)));
    // The shipped pipelines share the field settings: one field per scene.
    PlanningProblem pb = fieldOnlyProblem(scene, pipelines.front());
    for (const PipelineConfig& pipeline : pipelines) {
      pb.radiusMode = pipeline.radiusMode;
      pb.fixedRadius = pipeline.fixedRadius;
      const ReachabilityPrecheck check = runReachabilityPrecheck(pb, 1e-3);
      if (check.reachable) continue;
      ++unreachable;
      PlanRunOptions options;
      options.reachabilityCheck = false;
      const PlanRunResult run = runPlanPipeline(scene, test::testRobot(), pipeline, registry, {}, options);
      EXPECT_NE(run.record.status, PlanStatus::Success)
          << c.preset << " seed " << seed << " with " << pipeline.path << ": false unreachable ("
          << check.message << ")";
    }
  }
  // The presets are built to be solvable in their own modes.
  EXPECT_EQ(unreachable, 0) << c.preset;
}

std::string caseName(const ::testing::TestParamInfo<PresetCase>& info) {
  return info.param.preset;
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetReachability, ::testing::ValuesIn(kCases), caseName);

std::string envOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1) + 0.5)];
}

/** Opt-in campaign for docs/BENCHMARKS.md (session 5, the `unreachable` pre-check) (run with
 * --gtest_also_run_disabled_tests): MORPHPLAN_REACH_SEEDS seeds (default 1000, from
 * MORPHPLAN_REACH_FIRST_SEED, default 1) of MORPHPLAN_REACH_PRESET (default narrow_gaps) at its shipped
 * (default generator) size with MORPHPLAN_REACH_PIPELINE (default shape_adaptive.yaml);
 * MORPHPLAN_REACH_EDT=separable builds the field with the exact separable transform instead of the
 * pipeline's. Prints the verdict counts, the false unreachable count and the check's wall-time percentiles.
 */
TEST(PresetReachabilityCampaign, DISABLED_ShippedSize) {
  const std::string preset = envOr("MORPHPLAN_REACH_PRESET", "narrow_gaps");
  const std::string file = envOr("MORPHPLAN_REACH_PIPELINE", "shape_adaptive.yaml");
  const int seeds = std::stoi(envOr("MORPHPLAN_REACH_SEEDS", "1000"));
  const int first = std::stoi(envOr("MORPHPLAN_REACH_FIRST_SEED", "1"));
  PipelineConfig pipeline = test::shippedPipeline(file);
  // MORPHPLAN_REACH_EDT=separable: the exact transform, several times faster to build.
  if (envOr("MORPHPLAN_REACH_EDT", "") == "separable") pipeline.fieldMethod = EdtMethod::Separable;
  const PluginRegistry registry = makeBuiltinRegistry();
  std::vector<double> times, fieldTimes;
  int unreachable = 0, falseUnreachable = 0;
  for (int seed = first; seed < first + seeds; ++seed) {
    const auto scene = std::make_shared<const Scene>(generateScene(preset, static_cast<std::uint64_t>(seed)));
    const auto t0 = std::chrono::steady_clock::now();
    const PlanningProblem pb = fieldOnlyProblem(scene, pipeline);
    fieldTimes.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    const ReachabilityPrecheck check = runReachabilityPrecheck(pb, 1e-3);
    times.push_back(check.wallTimeS);
    if (check.reachable) continue;
    ++unreachable;
    PlanRunOptions options;
    options.reachabilityCheck = false;
    const PlanRunResult run = runPlanPipeline(scene, test::testRobot(), pipeline, registry, {}, options);
    const bool falseVerdict = run.record.status == PlanStatus::Success;
    falseUnreachable += falseVerdict ? 1 : 0;
    std::cout << "seed " << seed << ": " << check.message
              << "; planners without the check: " << toString(run.record.status) << "\n";
  }
  std::cout << "campaign preset " << preset << " pipeline " << file << " edt "
            << (pipeline.fieldMethod == EdtMethod::Separable ? "separable" : "dynamic_edt3d") << " seeds "
            << first << ".." << first + seeds - 1 << ": unreachable " << unreachable << ", false unreachable "
            << falseUnreachable << "; check wall time p50 " << percentile(times, 0.5) << " s, p99 "
            << percentile(times, 0.99) << " s, max " << percentile(times, 1.0) << " s; field build p50 "
            << percentile(fieldTimes, 0.5) << " s\n";
  EXPECT_EQ(falseUnreachable, 0);
}

}  // namespace
}  // namespace morphplan
