#include <gtest/gtest.h>

#include "core/errors.h"
#include "plugins/api/registry.h"

using namespace morphplan;

namespace {

// A real (if trivial) front-end: it reports the straight segment between start and goal.
class SegmentFrontEnd : public FrontEnd {
 public:
  explicit SegmentFrontEnd(double speed) : speed_(speed) {}
  FrontEndResult plan(const PlanningProblem& problem) override {
    FrontEndResult result;
    result.status = PlanStatus::Success;
    Waypoint a, b;
    a.p = problem.startPosition;
    b.p = problem.goalPosition;
    b.t = (b.p - a.p).norm() / speed_;
    result.waypoints = {a, b};
    return result;
  }

 private:
  double speed_;
};

PluginRegistry registryWithSegment() {
  PluginRegistry registry;
  registry.addFrontEnd(
      "segment",
      [](const Params& p) { return std::make_unique<SegmentFrontEnd>(p.getPositive("speed", 1.0)); },
      "straight segment");
  return registry;
}

}  // namespace

TEST(PluginRegistry, CreatesRegisteredComponentWithParameters) {
  const PluginRegistry registry = registryWithSegment();
  const Params params(YAML::Load("speed: 2.0"), "pipe.yaml: frontend.params");
  FrontEndPtr fe = registry.makeFrontEnd("segment", params);
  ASSERT_TRUE(fe);
  PlanningProblem problem;
  problem.goalPosition = Eigen::Vector3d(4, 0, 0);
  const FrontEndResult r = fe->plan(problem);
  ASSERT_EQ(r.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(r.waypoints[1].t, 2.0);
  EXPECT_EQ(registry.describe("segment"), "straight segment");
}

TEST(PluginRegistry, UnknownTypeListsKnownNames) {
  const PluginRegistry registry = registryWithSegment();
  try {
    registry.makeFrontEnd("segmnet", Params("pipe.yaml: frontend"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown front-end type 'segmnet'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("known: segment"), std::string::npos) << msg;
  }
  EXPECT_THROW(registry.makeOptimizer("segment", Params()), InputError);
  EXPECT_THROW(registry.makeController("segment", Params()), InputError);
}

TEST(PluginRegistry, UnknownParameterKeyIsAnError) {
  const PluginRegistry registry = registryWithSegment();
  const Params params(YAML::Load("speed: 2.0\nsped: 3.0"), "pipe.yaml: frontend.params");
  try {
    registry.makeFrontEnd("segment", params);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key(s): sped"), std::string::npos) << e.what();
  }
}

TEST(PluginRegistry, DuplicateNamesAreRejected) {
  PluginRegistry registry = registryWithSegment();
  EXPECT_THROW(registry.addFrontEnd("segment", [](const Params&) { return FrontEndPtr(); }), InputError);
  EXPECT_EQ(registry.frontEndNames(), std::vector<std::string>{"segment"});
}

TEST(PluginRegistry, MissingLibraryIsAnInputErrorNamingThePath) {
  PluginRegistry registry;
  try {
    registry.loadLibrary("/nonexistent/libplugin.so");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/nonexistent/libplugin.so");
  }
}
