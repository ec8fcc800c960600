// One parametrised test over every registered front-end on shared problems; every returned path
// is re-checked with the exact FCL checker at <= 2 cm steps and, where velocities are known,
// against the dynamic limits.
#include <gtest/gtest.h>

#include <chrono>

#include "core/scene.h"
#include "pipeline/builtin_plugins.h"
#include "tests/frontends/frontend_test_support.h"

namespace morphplan {
namespace {

using test::makeProblem;

std::vector<std::string> frontEndNames() {
  return makeBuiltinRegistry().frontEndNames();
}

FrontEndPtr make(const std::string& name) {
  PluginRegistry reg = makeBuiltinRegistry();
  return reg.makeFrontEnd(name, Params(YAML::Node(YAML::NodeType::Map), "test.frontend.params"));
}

bool isKinodynamicSearch(const std::string& name) {
  return name == "kinodynamic_astar";
}

/** Budget per query: the A* stops at its first solution; anytime OMPL planners use it all; the
 *  control-based SST needs longer to reach the goal region in 8-D. */
double budgetFor(const std::string& name) {
  if (isKinodynamicSearch(name)) return 2.0;
  return name == "ompl_sst" ? 3.0 : 0.5;
}

class FrontEndTest : public ::testing::TestWithParam<std::string> {
 protected:
  void expectVerified(const PlanningProblem& pb, const FrontEndResult& res) {
    ASSERT_TRUE(res.success()) << toString(res.status) << ": " << res.message;
    ASSERT_GE(res.waypoints.size(), 2u);
    EXPECT_TRUE(res.waypoints.front().p.isApprox(pb.startPosition, 1e-9));
    EXPECT_LT((res.waypoints.back().p - pb.goalPosition).norm(), 1e-6);
    EXPECT_DOUBLE_EQ(res.waypoints.front().t, 0.0);
    EXPECT_GT(res.stats.pathLength, (pb.goalPosition - pb.startPosition).norm() - 1e-6);
    EXPECT_EQ(res.frontend, GetParam());
    const test::Verification v = test::verifyPath(pb, res.waypoints);
    EXPECT_TRUE(v.collisionFree) << v.detail;
    EXPECT_TRUE(v.withinLimits) << v.detail;
    EXPECT_TRUE(v.radiusInRange) << v.detail;
  }
  /** x-crossing of the wall plane at x = 3: the |y| of the path there. */
  static double crossingY(const std::vector<Waypoint>& w) {
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      for (int k = 0; k <= 200; ++k) {
        const auto s = test::samplePath(w[i], w[i + 1], k / 200.0);
        if (s.x[0] >= 3.0) return std::abs(s.x[1]);
      }
    }
    return -1.0;
  }
};

TEST_P(FrontEndTest, OpenSpace) {
  auto scene = test::openScene();
  const auto pb =
      makeProblem(scene, {0.5, -1.0, 0.8}, {5.0, 1.5, 1.4}, RadiusMode::Adaptive, budgetFor(GetParam()));
  const FrontEndResult res = make(GetParam())->plan(pb);
  expectVerified(pb, res);
  // Nothing to avoid: no reason to shrink (SST samples radius accelerations at random and is
  // not held to this).
  double minR = 1e9;
  for (const auto& w : res.waypoints) minR = std::min(minR, w.r);
  if (GetParam() != "ompl_sst") {
    EXPECT_GT(minR, 0.19);
  }
}

TEST_P(FrontEndTest, WallGapAdaptive) {
  auto scene = test::wallScene();
  const auto pb =
      makeProblem(scene, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::Adaptive, budgetFor(GetParam()));
  const FrontEndResult res = make(GetParam())->plan(pb);
  expectVerified(pb, res);
  if (isKinodynamicSearch(GetParam())) {
    // The shape-adaptive search shrinks and takes the gap.
    EXPECT_LT(crossingY(res.waypoints), 0.2);
    double minR = 1e9;
    for (const auto& w : res.waypoints) minR = std::min(minR, w.r);
    EXPECT_LT(minR, 0.17);
  }
}

TEST_P(FrontEndTest, WallGapMaxSizeDetours) {
  auto scene = test::wallScene();
  const auto pb =
      makeProblem(scene, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::MaxSize, budgetFor(GetParam()));
  const FrontEndResult res = make(GetParam())->plan(pb);
  expectVerified(pb, res);
  EXPECT_GT(crossingY(res.waypoints), 2.0);
  for (const auto& w : res.waypoints) EXPECT_NEAR(w.r, pb.robot->maxRadius(), 1e-9);
}

TEST_P(FrontEndTest, WallGapMinSize) {
  auto scene = test::wallScene();
  const auto pb =
      makeProblem(scene, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::MinSize, budgetFor(GetParam()));
  const FrontEndResult res = make(GetParam())->plan(pb);
  expectVerified(pb, res);
  for (const auto& w : res.waypoints) EXPECT_NEAR(w.r, pb.robot->minRadius(), 1e-9);
  if (isKinodynamicSearch(GetParam())) {
    EXPECT_LT(crossingY(res.waypoints), 0.2);
  }
}

TEST_P(FrontEndTest, StartInCollision) {
  auto scene = test::wallScene();
  const auto pb = makeProblem(scene, {3.0, 1.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::Adaptive, 0.5);
  const FrontEndResult res = make(GetParam())->plan(pb);
  EXPECT_EQ(res.status, PlanStatus::StartInCollision) << toString(res.status);
  EXPECT_TRUE(res.waypoints.empty());
}

TEST_P(FrontEndTest, GoalInCollision) {
  auto scene = test::wallScene();
  const auto pb = makeProblem(scene, {1.0, 0.0, 1.0}, {3.0, -1.0, 1.0}, RadiusMode::Adaptive, 0.5);
  const FrontEndResult res = make(GetParam())->plan(pb);
  EXPECT_EQ(res.status, PlanStatus::GoalInCollision) << toString(res.status);
}

TEST_P(FrontEndTest, UnreachableGoalEndsWithinTheBudget) {
  auto scene = test::sealedGoalScene();
  const double budget = 0.4;
  const auto pb = makeProblem(scene, {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::Adaptive, budget);
  const auto t0 = std::chrono::steady_clock::now();
  const FrontEndResult res = make(GetParam())->plan(pb);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(res.status == PlanStatus::NoPath || res.status == PlanStatus::Timeout ||
              res.status == PlanStatus::OutOfNodes)
      << toString(res.status);
  EXPECT_LT(elapsed, 2.0 * budget + 0.3);
  EXPECT_TRUE(res.waypoints.empty());
}

#if defined(__SANITIZE_ADDRESS__)
constexpr double kInstrumentedSlowdown = 4.0;
#else
constexpr double kInstrumentedSlowdown = 1.0;
#endif

TEST_P(FrontEndTest, CorridorOnGeb079) {
  // The map's distance field and FCL tree are built once for every front-end.
  static const PlanningProblem shared =
      makeProblem(loadScene(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/maps/geb079.bt"), test::kGebStart,
                  test::kGebGoal, RadiusMode::Adaptive, 1.0);
  PlanningProblem pb = shared;
  // SST is anytime and stops on this wall-clock budget, sized for a Release build; under
  // AddressSanitizer the same search runs 3-5x slower (the sanitizer stage timed it out at 3 s).
  pb.timeBudgetS =
      (isKinodynamicSearch(GetParam()) || GetParam() == "ompl_sst" ? 3.0 : 1.0) * kInstrumentedSlowdown;
  const FrontEndResult res = make(GetParam())->plan(pb);
  expectVerified(pb, res);
}

INSTANTIATE_TEST_SUITE_P(AllFrontEnds, FrontEndTest, ::testing::ValuesIn(frontEndNames()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

}  // namespace
}  // namespace morphplan
