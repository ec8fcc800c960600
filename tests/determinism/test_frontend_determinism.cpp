// The PRM family is reproducible: the same seed gives the same roadmap, path and statistics,
// in-process and without a state-check limit (the roadmap_samples work limit ends the search,
// not the clock). OMPL's own PRM::solve is not (a solution thread races the roadmap growth).
#include <gtest/gtest.h>

#include <iostream>

#include "core/errors.h"
#include "pipeline/builtin_plugins.h"
#include "plugins/api/frontend.h"
#include "tests/frontends/frontend_test_support.h"

namespace {

using namespace morphplan;

/** A front-end by registered type with inline YAML parameters. */
FrontEndPtr makeFrontEnd(const std::string& type, const std::string& yaml = "{}") {
  return makeBuiltinRegistry().makeFrontEnd(type, Params(YAML::Load(yaml), "frontend.params"));
}

/** Everything but the wall time. */
void expectSameResult(const FrontEndResult& a, const FrontEndResult& b, const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.message, b.message) << what;
  EXPECT_EQ(a.stats.expandedNodes, b.stats.expandedNodes) << what;
  EXPECT_EQ(a.stats.cost, b.stats.cost) << what;
  EXPECT_EQ(a.stats.pathLength, b.stats.pathLength) << what;
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size()) << what;
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    EXPECT_EQ(a.waypoints[i].t, b.waypoints[i].t) << what << ", waypoint " << i;
    EXPECT_EQ(a.waypoints[i].p, b.waypoints[i].p) << what << ", waypoint " << i;
    EXPECT_EQ(a.waypoints[i].r, b.waypoints[i].r) << what << ", waypoint " << i;
  }
}

class RoadmapDeterminism : public ::testing::TestWithParam<std::string> {};

// Through the 0.40 m gap of the wall scene (or around the wall), 10 s cap: the default work limit
// ends the search well before the cap, so the answer must not depend on timing.
TEST_P(RoadmapDeterminism, SameSeedSameResultWithoutStateCheckLimit) {
  const PlanningProblem problem =
      test::makeProblem(test::wallScene(), {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::Adaptive, 10.0, 5);
  const FrontEndResult first = makeFrontEnd(GetParam())->plan(problem);
  const FrontEndResult second = makeFrontEnd(GetParam())->plan(problem);
  std::cout << "[ roadmap  ] " << GetParam() << ": " << toString(first.status) << ", "
            << first.stats.expandedNodes << " state checks, " << first.stats.wallTimeS << " s / "
            << second.stats.wallTimeS << " s, cost " << first.stats.cost << "\n";
  ASSERT_NE(first.status, PlanStatus::Timeout) << "stopped by the clock: the comparison proves nothing";
  EXPECT_TRUE(first.success()) << first.message;
  expectSameResult(first, second, GetParam());
}

// The work limit is the roadmap_samples key: a smaller roadmap costs fewer state checks, the
// same smaller roadmap twice gives the same answer.
TEST_P(RoadmapDeterminism, RoadmapSamplesIsTheWorkLimit) {
  const PlanningProblem problem =
      test::makeProblem(test::wallScene(), {1.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, RadiusMode::Adaptive, 10.0, 7);
  const FrontEndResult small = makeFrontEnd(GetParam(), "{roadmap_samples: 150}")->plan(problem);
  const FrontEndResult smallAgain = makeFrontEnd(GetParam(), "{roadmap_samples: 150}")->plan(problem);
  const FrontEndResult large = makeFrontEnd(GetParam(), "{roadmap_samples: 900}")->plan(problem);
  ASSERT_NE(small.status, PlanStatus::Timeout);
  ASSERT_NE(large.status, PlanStatus::Timeout);
  expectSameResult(small, smallAgain, GetParam() + " with roadmap_samples 150");
  EXPECT_LT(small.stats.expandedNodes, large.stats.expandedNodes);
}

INSTANTIATE_TEST_SUITE_P(PrmFamily, RoadmapDeterminism, ::testing::Values("ompl_prmstar", "ompl_lazyprmstar"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

TEST(RoadmapSamples, OnlyThePrmFamilyTakesIt) {
  try {
    makeFrontEnd("ompl_rrtconnect", "{roadmap_samples: 100}");
    FAIL() << "ompl_rrtconnect accepted roadmap_samples";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("roadmap_samples"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeFrontEnd("ompl_prmstar", "{roadmap_samples: -1}"), InputError);
  EXPECT_NO_THROW(makeFrontEnd("ompl_lazyprmstar", "{roadmap_samples: 10}"));
}

}  // namespace
