// Regressions of issue #13 ("no plan lost to a hair"): the six Table I scenes (narrow_gaps seeds
// 5001..6000, the bench's full size) that ended `verification_failed` on main at 9f1eba3, each
// planned with the shipped pipeline and its retries. Budgets no loaded machine reaches, so the
// runs end on their tolerances (deterministic).
#include <gtest/gtest.h>

#include <memory>

#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan {
namespace {

PlanRunResult planTable1Scene(std::uint64_t seed, const char* pipelineFile) {
  const ScenePtr scene = std::make_shared<Scene>(generateScene("narrow_gaps", seed));
  PipelineConfig cfg = test::shippedPipeline(pipelineFile);
  cfg.frontendTimeBudgetS = cfg.optimizerTimeBudgetS = cfg.totalTimeBudgetS = 60.0;
  const PlanningProblem p = test::makeProblem(scene, cfg, seed);
  return runPlanPipeline(p, cfg, makeBuiltinRegistry());
}

// The max-size path rounds a wall's end next to the side of the bounds. With the bounding
// sphere alone as the bounds penalty's target the tilted body sat on the bounds' face (y =
// 9.78 m, within the 3 mm sweep tolerance), and every retry, raised or pinned, went back there.
// The bounds now keep the safety margin like any obstacle.
class MaxSizeAtTheBounds : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(MaxSizeAtTheBounds, Verifies) {
  const PlanRunResult run = planTable1Scene(GetParam(), "max_size.yaml");
  EXPECT_TRUE(run.success()) << run.record.message;
}

INSTANTIATE_TEST_SUITE_P(Table1Seeds, MaxSizeAtTheBounds, ::testing::Values(5027, 5264, 5311, 5793, 5946));

// Seed 5793 touched nothing but the bounds: its first attempt verifies now.
TEST(BoundsMargin, NarrowGaps5793MaxSizeVerifiesOnTheFirstAttempt) {
  const PlanRunResult run = planTable1Scene(5793, "max_size.yaml");
  ASSERT_TRUE(run.success()) << run.record.message;
  EXPECT_EQ(run.record.attempts, 1);
}

// Adaptive seed 5304: attempt 1 cuts into a box at t = 2.4 s, the stiffer retry collides in the
// second wall's gap; the last retry used to add 100x weights and a 12 cm wider margin to its two
// pins, which squeezed the radius to [0.068, 0.215] m in the gaps (`radius_range`). The pinned
// retry now runs at the base weights and a margin one step wider: the pins are the repair.
TEST(PinnedRetry, NarrowGaps5304AdaptiveVerifiesOnThePinnedRetry) {
  const PlanRunResult run = planTable1Scene(5304, "shape_adaptive.yaml");
  ASSERT_TRUE(run.success()) << run.record.message;
  EXPECT_EQ(run.record.attempts, 3);
}

}  // namespace
}  // namespace morphplan
