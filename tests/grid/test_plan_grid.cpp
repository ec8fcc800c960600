// The plan grid: every registered front-end x every registered optimizer x every scene preset x
// every radius mode through the whole pipeline (runPlanPipeline). A success must pass an
// independent dense FCL re-check of body and payload and match its stored metrics; a failure
// must be the one recorded, with a person's reason, in reference_metrics.yaml. Nothing here names
// a plugin: a newly registered one joins the grid and fails until it has a reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include "pipeline/plan_pipeline.h"
#include "tests/factory/trajectory_recheck.h"
#include "tests/grid/grid_combinations.h"
#include "tests/grid/reference_file.h"

namespace morphplan::test {
namespace {

const std::string& referencePath() {
  static const std::string path = gridFile("reference_metrics.yaml");
  return path;
}

const ReferenceFile& references() {
  static const ReferenceFile file = loadReferenceFile(referencePath());
  return file;
}

/** Outcomes observed in this process, written to the reference file at the end when asked to. */
std::mutex observedMutex;
std::map<std::string, ReferenceEntry> observed;

class ReferenceWriter : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!referenceUpdateRequested() || observed.empty()) return;
    ReferenceFile file = loadReferenceFile(referencePath());
    mergeObserved(file, observed);
    std::set<std::string> registered;
    for (const GridCombination& c : registeredCombinations()) registered.insert(c.key());
    for (auto it = file.entries.begin(); it != file.entries.end();)
      it = registered.count(it->first) ? std::next(it) : file.entries.erase(it);
    saveReferenceFile(referencePath(), file);
    std::printf("[ grid     ] wrote %zu observed outcomes to %s\n", observed.size(), referencePath().c_str());
  }
};
[[maybe_unused]] ::testing::Environment* const writer =
    ::testing::AddGlobalTestEnvironment(new ReferenceWriter);

/** What a run produced, in reference form (wall times left out: they are not reproducible). */
ReferenceEntry observe(const PlanRunResult& run) {
  ReferenceEntry e;
  e.expect = toString(run.record.status);
  e.attempts = run.record.attempts;
  if (!run.success()) {
    e.observed = run.record.message;
    return e;
  }
  for (const auto& [name, value] : run.record.metrics)
    if (name.size() < 7 || name.compare(name.size() - 7, 7, "_time_s") != 0) e.metrics[name] = value;
  e.metrics["frontend_cost"] = run.record.frontend.stats.cost;
  e.metrics["frontend_path_length_m"] = run.record.frontend.stats.pathLength;
  e.metrics["frontend_expanded_nodes"] = static_cast<double>(run.record.frontend.stats.expandedNodes);
  return e;
}

/** Independent exact checkers, one per scene (its payload settings are the same in every mode),
 *  built once. */
const FclCollisionChecker& checkerFor(const PlanningProblem& problem) {
  static std::mutex mutex;
  static std::map<const Scene*, std::shared_ptr<FclCollisionChecker>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[problem.scene.get()];
  if (!slot) slot = independentChecker(problem);
  return *slot;
}

void compareWithReference(const std::string& key, const ReferenceEntry& seen) {
  const auto it = references().entries.find(key);
  ASSERT_NE(it, references().entries.end())
      << "no reference for " << key << " in " << referencePath() << " (observed " << seen.expect
      << "). A newly registered plugin gets its references on purpose: run\n  " << regenerateCommand()
      << "\nreview the diff, and give every expected failure a `reason:`.";
  const ReferenceEntry& ref = it->second;
  ASSERT_EQ(seen.expect, ref.expect) << key << ": " << seen.observed;
  if (ref.expect != "success") {
    EXPECT_FALSE(ref.reason.empty()) << key << " is expected to end in " << ref.expect
                                     << " but the reference gives no `reason:`; explain why in "
                                     << referencePath();
    return;
  }
  EXPECT_EQ(seen.attempts, ref.attempts) << key << ": optimizer attempts";
  const double rel = references().relativeTolerance, abs = references().absoluteTolerance;
  for (const auto& [name, value] : ref.metrics) {
    const auto m = seen.metrics.find(name);
    if (m == seen.metrics.end()) {
      ADD_FAILURE() << key << ": metric " << name << " is no longer reported";
      continue;
    }
    EXPECT_NEAR(m->second, value, abs + rel * std::abs(value)) << key << ": " << name;
  }
  for (const auto& [name, value] : seen.metrics)
    EXPECT_TRUE(ref.metrics.count(name)) << key << ": new metric " << name << " = " << value
                                         << " has no reference; run " << regenerateCommand();
}

class PlanGrid : public ::testing::TestWithParam<GridCombination> {};

TEST_P(PlanGrid, VerifiedSuccessOrTheRecordedFailure) {
  const GridCombination& c = GetParam();
  const PipelineConfig pipeline = gridPipeline(c);
  const PlanningProblem& problem = gridProblem(c, pipeline);
  const PlanRunResult run = runPlanPipeline(problem, pipeline, gridRegistry());
  const ReferenceEntry seen = observe(run);
  RecordProperty("plan_status", seen.expect);
  const auto timeOf = [&](const char* key) {
    const auto m = run.record.metrics.find(key);
    return m == run.record.metrics.end() ? 0.0 : m->second;
  };
  std::printf("[ plan     ] %-66s %-18s front-end %.2f s, optimizer %.2f s (%d), verify %.2f s\n",
              c.key().c_str(), seen.expect.c_str(), timeOf("frontend_time_s"), timeOf("optimizer_time_s"),
              run.record.attempts, timeOf("verify_time_s"));
  if (run.success()) {
    // A success is only what the independent exact check confirms, whatever the pipeline said.
    const RecheckResult recheck =
        recheckTrajectory(problem, run.record.trajectory, checkerFor(problem), run.record.yaw);
    ASSERT_TRUE(recheck.passed) << c.key() << ": " << recheck.failure;
    if (problem.radiusMode != RadiusMode::Adaptive) {
      for (double t = 0.0; t <= run.record.trajectory.duration(); t += 0.05)
        ASSERT_NEAR(run.record.trajectory.evaluate(t)(3), problem.lowerRadius(), 1e-6)
            << c.key() << ", t = " << t;
    }
  } else {
    EXPECT_TRUE(run.record.trajectory.empty()) << c.key() << ": a failed plan must not carry a trajectory";
  }
  // The clock is only a safety cap (grid_settings.yaml): a run it stops cannot be reproduced.
  EXPECT_NE(run.record.status, PlanStatus::Timeout)
      << c.key() << " was stopped by the wall-clock cap, so its outcome is not reproducible: give "
      << c.frontend << " (or " << c.optimizer << ") a work limit under frontend_params / optimizer_params in "
      << gridFile("grid_settings.yaml");
  if (referenceUpdateRequested()) {
    const std::lock_guard<std::mutex> lock(observedMutex);
    observed[c.key()] = seen;
    return;
  }
  compareWithReference(c.key(), seen);
}

INSTANTIATE_TEST_SUITE_P(Registered, PlanGrid, ::testing::ValuesIn(registeredCombinations()),
                         [](const ::testing::TestParamInfo<GridCombination>& param_info) {
                           return param_info.param.testName();
                         });

// A reference whose combination is no longer registered (a plugin removed or renamed) is stale.
TEST(PlanGridReferences, EveryEntryIsARegisteredCombination) {
  if (referenceUpdateRequested()) GTEST_SKIP() << "regenerating: stale entries are dropped";
  std::set<std::string> registered;
  for (const GridCombination& c : registeredCombinations()) registered.insert(c.key());
  for (const auto& [key, entry] : references().entries)
    EXPECT_TRUE(registered.count(key)) << key << " is in " << referencePath()
                                       << " but not registered: delete it or run " << regenerateCommand();
}

}  // namespace
}  // namespace morphplan::test
