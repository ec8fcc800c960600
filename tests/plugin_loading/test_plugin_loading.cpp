#include <gtest/gtest.h>

#include "core/errors.h"
#include "plugins/api/registry.h"

using namespace morphplan;

TEST(PluginLoading, LoadsSharedLibraryAndCreatesItsFrontEnd) {
  PluginRegistry registry;
  registry.loadLibrary(MORPHPLAN_EXAMPLE_PLUGIN);
  ASSERT_EQ(registry.frontEndNames(), std::vector<std::string>{"straight_line"});
  FrontEndPtr fe = registry.makeFrontEnd("straight_line", Params(YAML::Load("speed: 2.0"), "plugin params"));
  PlanningProblem problem;  // no collision models: the plugin then only times the segment
  problem.startPosition = Eigen::Vector3d(0, 0, 1);
  problem.goalPosition = Eigen::Vector3d(3, 4, 1);
  const FrontEndResult r = fe->plan(problem);
  ASSERT_EQ(r.status, PlanStatus::Success);
  EXPECT_NEAR(r.waypoints.back().t, 2.5, 1e-12);
  EXPECT_NEAR(r.stats.pathLength, 5.0, 1e-12);
}

TEST(PluginLoading, PluginParametersAreCheckedByTheHost) {
  PluginRegistry registry;
  registry.loadLibrary(MORPHPLAN_EXAMPLE_PLUGIN);
  EXPECT_THROW(registry.makeFrontEnd("straight_line", Params(YAML::Load("sped: 2.0"), "p")), InputError);
}

TEST(PluginLoading, LibraryWithoutEntryPointIsRejected) {
  PluginRegistry registry;
  try {
    registry.loadLibrary("libm.so.6");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no morphplan_register_plugins entry point"), std::string::npos);
  }
}
