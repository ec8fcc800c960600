// Front-ends from a moving start (a stitched replan): the kinodynamic A* starts from the start's
// [v, v_r] and never leaves the limits, even from v_max; the OMPL front-ends accept the start
// (the geometric ones ignore its velocity, SST keeps it inside its state bounds).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/params.h"
#include "tests/stitching/stitching_support.h"

namespace morphplan::test {
namespace {

FrontEndResult runFrontEnd(const std::string& type, const PlanningProblem& problem) {
  const PluginRegistry registry = makeBuiltinRegistry();
  return registry.makeFrontEnd(type, Params(YAML::Load("{}"), "test"))->plan(problem);
}

PlanningProblem movingStart(const Eigen::Vector3d& velocity, double radiusRate) {
  PlanningProblem pb =
      problemOn(openScene(), Eigen::Vector3d(1.5, -1.0, 1.0), Eigen::Vector3d(5.0, 1.5, 1.0));
  StitchState s;
  s.p = pb.startPosition;
  s.v = velocity;
  s.a = Eigen::Vector3d(0.0, 1.5, 0.0);
  s.j = Eigen::Vector3d(1.0, 0.0, 0.0);
  s.r = 0.18;
  s.rDot = radiusRate;
  applyStartState(pb, s);
  pb.timeBudgetS = 5.0;
  return pb;
}

TEST(MovingStartFrontEnds, KinodynamicAStarStartsFromTheStateAndKeepsTheLimits) {
  // At v_max, across the direction to the goal (the first primitives must turn it).
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0.0, -1.0, 0.0), Eigen::Vector3d(-1.0, 0.0, 0.0)}) {
    const PlanningProblem pb = movingStart(2.0 * dir, -0.2);
    ASSERT_NEAR(pb.startVelocity.norm(), pb.limits.maxVel, 1e-12);
    const FrontEndResult r = runFrontEnd("kinodynamic_astar", pb);
    ASSERT_EQ(r.status, PlanStatus::Success) << r.message;
    ASSERT_GE(r.waypoints.size(), 2u);
    const Waypoint& w0 = r.waypoints.front();
    EXPECT_TRUE(w0.hasVelocity);
    EXPECT_LT((w0.v - pb.startVelocity).norm(), 1e-9);
    EXPECT_NEAR(w0.vr, pb.startRadiusRate, 1e-9);
    // The A*'s primitives are constant-acceleration: |v| on one is largest at an end, so the
    // waypoint velocities bound the whole path.
    for (const Waypoint& w : r.waypoints) {
      EXPECT_LE(w.v.norm(), pb.limits.maxVel * (1.0 + 1e-9)) << "t = " << w.t;
      EXPECT_LE(std::abs(w.vr), pb.limits.maxRadiusRate * (1.0 + 1e-9)) << "t = " << w.t;
    }
  }
}

TEST(MovingStartFrontEnds, OmplFrontEndsAcceptAMovingStart) {
  // A hair above v_max (the verifier's tolerance lets a committed trajectory sit there).
  const PlanningProblem pb = movingStart(Eigen::Vector3d(2.02, 0.0, 0.0), 0.1);
  for (const char* type : {"ompl_rrtconnect", "ompl_sst"}) {
    const FrontEndResult r = runFrontEnd(type, pb);
    EXPECT_EQ(r.status, PlanStatus::Success) << type << ": " << r.message;
    if (r.waypoints.empty()) continue;
    EXPECT_LT((r.waypoints.front().p - pb.startPosition).norm(), 1e-9) << type;
  }
}

}  // namespace
}  // namespace morphplan::test
