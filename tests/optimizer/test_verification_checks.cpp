// The table of named verification checks: it lists every check the verifier reports, and each
// entry fails (under its own name) on a trajectory built to violate it and nothing before it.
#include <gtest/gtest.h>

#include <memory>

#include "core/robot_model.h"
#include "pipeline/planning_query.h"
#include "pipeline/trajectory_verifier.h"
#include "pipeline/verification_checks.h"

namespace morphplan {
namespace {

// A 6 x 2 x 2 m room with one low box (top at z = 0.9 m) in the middle, start and goal at
// z = 1.2 m: a straight flight clears the box with the ring, not with a hanging payload.
ScenePtr lowBoxRoom() {
  static ScenePtr scene = [] {
    auto s = std::make_shared<Scene>();
    s->name = "low_box_room";
    s->resolution = 0.05;
    s->bounds.min = Eigen::Vector3d(0.0, 0.0, 0.0);
    s->bounds.max = Eigen::Vector3d(6.0, 2.0, 2.0);
    Primitive box;
    box.kind = Primitive::Kind::Box;
    box.centre = Eigen::Vector3d(3.0, 1.0, 0.45);
    box.size = Eigen::Vector3d(0.6, 2.0, 0.9);
    s->primitives.push_back(box);
    s->octree = rasterisePrimitives(s->primitives, s->bounds, s->resolution);
    s->start = EndpointState{Eigen::Vector3d(1.0, 1.0, 1.2), 0.17};
    s->goal = EndpointState{Eigen::Vector3d(5.0, 1.0, 1.2), 0.17};
    return ScenePtr(s);
  }();
  return scene;
}

PlanningProblem problem(bool withPayload = false) {
  PipelineConfig cfg;
  cfg.path = "test";
  if (withPayload) {
    cfg.usePayload = true;
    Payload payload;
    payload.size = Eigen::Vector3d(0.2, 0.2, 0.2);
    payload.offset = Eigen::Vector3d(0.0, 0.0, -0.3);
    cfg.payload = payload;
  }
  return makePlanningProblem(lowBoxRoom(), RobotModel::loadDefault(), cfg);
}

// One rest-to-rest quintic from `from` to `to` (position and radius) in T seconds.
PiecewiseTrajectory quintic(const Eigen::Vector4d& from, const Eigen::Vector4d& to, double T) {
  TrajectoryPiece piece;
  piece.duration = T;
  const Eigen::Vector4d d = to - from;
  piece.coefficients.row(0) = from.transpose();
  piece.coefficients.row(3) = 10.0 * d.transpose() / std::pow(T, 3);
  piece.coefficients.row(4) = -15.0 * d.transpose() / std::pow(T, 4);
  piece.coefficients.row(5) = 6.0 * d.transpose() / std::pow(T, 5);
  return PiecewiseTrajectory({piece});
}

Eigen::Vector4d at(const Eigen::Vector3d& p, double r) {
  Eigen::Vector4d s;
  s << p, r;
  return s;
}

// The start-to-goal quintic at radius r0 -> r1, slow enough for the default limits.
PiecewiseTrajectory flight(const PlanningProblem& p, double r0, double r1, double T = 20.0) {
  return quintic(at(p.startPosition, r0), at(p.goalPosition, r1), T);
}

std::string failedCheck(const PlanningProblem& p, const PiecewiseTrajectory& trajectory) {
  const VerificationResult v = verifyTrajectory(p, trajectory);
  EXPECT_EQ(v.passed, v.failedCheck.empty()) << v.message;
  if (!v.passed) {
    EXPECT_EQ(v.message.rfind(v.failedCheck, 0), 0u) << v.message;
  }
  return v.failedCheck;
}

TEST(VerificationChecks, TheTableListsEveryCheckInReportingOrder) {
  EXPECT_EQ(
      verificationCheckNames(),
      (std::vector<std::string>{"empty", "endpoint", "max_vel", "max_acc", "radius_range", "max_radius_rate",
                                "max_radius_acc", "payload_collision", "collision", "moving_obstacles"}));
  for (const VerificationCheck& check : verificationChecks()) {
    const bool hasFunction = std::visit([](auto fn) { return fn != nullptr; }, check.run);
    EXPECT_TRUE(hasFunction) << check.name;
  }
}

TEST(VerificationChecks, AFeasibleFlightPassesEveryCheck) {
  const PlanningProblem p = problem();
  EXPECT_EQ(failedCheck(p, flight(p, 0.17, 0.17)), "");
  EXPECT_EQ(failedCheck(p, flight(p, 0.15, 0.2)), "");
}

TEST(VerificationChecks, EachCheckFailsOnATrajectoryViolatingIt) {
  const PlanningProblem p = problem();
  EXPECT_EQ(failedCheck(p, PiecewiseTrajectory()), "empty");
  EXPECT_EQ(failedCheck(p, quintic(at(p.startPosition + Eigen::Vector3d(0.0, 0.1, 0.0), 0.17),
                                   at(p.goalPosition, 0.17), 20.0)),
            "endpoint");
  EXPECT_EQ(failedCheck(p, quintic(at(p.startPosition, 0.17),
                                   at(p.goalPosition + Eigen::Vector3d(0.0, 0.0, 0.1), 0.17), 20.0)),
            "endpoint");
  // Each dynamic limit lowered in turn, far below what the flight needs (the others generous).
  auto withLimit = [&](double DynamicLimits::*limit) {
    PlanningProblem q = problem();
    q.limits = DynamicLimits{100.0, 100.0, 100.0, 100.0};
    q.limits.*limit = 1e-5;
    return q;
  };
  EXPECT_EQ(failedCheck(withLimit(&DynamicLimits::maxVel), flight(p, 0.15, 0.2)), "max_vel");
  EXPECT_EQ(failedCheck(withLimit(&DynamicLimits::maxAcc), flight(p, 0.15, 0.2)), "max_acc");
  EXPECT_EQ(failedCheck(withLimit(&DynamicLimits::maxRadiusRate), flight(p, 0.15, 0.2)), "max_radius_rate");
  EXPECT_EQ(failedCheck(withLimit(&DynamicLimits::maxRadiusAcc), flight(p, 0.15, 0.2)), "max_radius_acc");
  EXPECT_EQ(failedCheck(p, flight(p, 0.25, 0.25)), "radius_range");
  // Through the box at its height: the body collides.
  PlanningProblem low = p;
  low.startPosition.z() = low.goalPosition.z() = 0.6;
  EXPECT_EQ(failedCheck(low, flight(low, 0.17, 0.17)), "collision");
  // Over the box with a payload hanging below the ring: the payload collides, the body does not.
  const PlanningProblem carrying = problem(true);
  ASSERT_TRUE(carrying.payload.has_value());
  EXPECT_EQ(failedCheck(carrying, flight(carrying, 0.17, 0.17)), "payload_collision");
  // A sphere crossing the flight line at y = 1, x = 3 when the robot is there (t = 10 s of the
  // 20 s flight): free of the static map, caught by the moving-obstacle check.
  auto moving = std::make_shared<Scene>(*lowBoxRoom());
  DynamicObstacle crosser;
  crosser.name = "crosser";
  crosser.radius = 0.2;
  crosser.motion.start = Eigen::Vector3d(3.0, 1.0 - 0.5 * 10.0, 1.2);
  crosser.motion.velocity = Eigen::Vector3d(0.0, 0.5, 0.0);
  moving->dynamicObstacles.push_back(crosser);
  const PlanningProblem crossed = makePlanningProblem(moving, RobotModel::loadDefault(), PipelineConfig());
  EXPECT_EQ(failedCheck(crossed, flight(crossed, 0.17, 0.17)), "moving_obstacles");
}

TEST(VerificationChecks, TheEarliestFailureAlongTheFlightIsReported) {
  // Too fast (at the first sample after the start) and through the box (later): max_vel.
  PlanningProblem low = problem();
  low.startPosition.z() = low.goalPosition.z() = 0.6;
  low.limits.maxVel = 1e-3;
  EXPECT_EQ(failedCheck(low, flight(low, 0.17, 0.17)), "max_vel");
  // The radius rate limit only binds where the radius may change: a drift within the radius
  // tolerance of a fixed-size mode passes there and fails in adaptive mode.
  PlanningProblem fixed = problem();
  fixed.radiusMode = RadiusMode::MinSize;
  fixed.limits.maxRadiusRate = 1e-5;
  const double r = fixed.lowerRadius();
  const PiecewiseTrajectory drift = flight(fixed, r - 5e-4, r + 5e-4);
  EXPECT_EQ(failedCheck(fixed, drift), "");
  PlanningProblem adaptive = problem();
  adaptive.limits.maxRadiusRate = 1e-5;
  EXPECT_EQ(failedCheck(adaptive, flight(adaptive, 0.17 - 5e-4, 0.17 + 5e-4)), "max_radius_rate");
}

}  // namespace
}  // namespace morphplan
