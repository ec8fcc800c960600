// The verifier's `moving_obstacles` check: a contact that lasts less than the gap between two
// verified poses is still caught (the conservative sweep in time), an obstacle that crosses the
// path behind the robot is not flagged, the payload is checked, and obstacle time is scene time.
#include <gtest/gtest.h>

#include <memory>

#include "collision/moving_obstacle_fcl.h"
#include "core/flatness.h"
#include "core/robot_model.h"
#include "pipeline/planning_query.h"
#include "pipeline/trajectory_verifier.h"

namespace morphplan {
namespace {

constexpr double kT = 8.0;  // flight time: at most 0.94 m/s, so the poses are maxStep apart

// A 6 x 2 x 2 m room, empty but for a small box in a corner; start and goal at z = 1.2 m.
ScenePtr room(std::vector<DynamicObstacle> obstacles) {
  auto s = std::make_shared<Scene>();
  s->name = "moving_room";
  s->resolution = 0.05;
  s->bounds.max = Eigen::Vector3d(6.0, 2.0, 2.0);
  Primitive box;
  box.centre = Eigen::Vector3d(0.3, 0.3, 0.3);
  box.size = Eigen::Vector3d(0.2, 0.2, 0.2);
  s->primitives.push_back(box);
  s->octree = rasterisePrimitives(s->primitives, s->bounds, s->resolution);
  s->start = EndpointState{Eigen::Vector3d(1.0, 1.0, 1.2), 0.17};
  s->goal = EndpointState{Eigen::Vector3d(5.0, 1.0, 1.2), 0.17};
  s->dynamicObstacles = std::move(obstacles);
  return s;
}

PlanningProblem problemIn(ScenePtr scene, bool withPayload = false) {
  PipelineConfig cfg;
  cfg.path = "test";
  if (withPayload) {
    cfg.usePayload = true;
    Payload payload;
    payload.size = Eigen::Vector3d(0.2, 0.2, 0.2);
    payload.offset = Eigen::Vector3d(0.0, 0.0, -0.3);
    cfg.payload = payload;
  }
  return makePlanningProblem(std::move(scene), RobotModel::loadDefault(), cfg);
}

// The rest-to-rest quintic from start to goal at r = 0.17 m in kT seconds.
PiecewiseTrajectory flight(const PlanningProblem& p) {
  TrajectoryPiece piece;
  piece.duration = kT;
  Eigen::Vector4d from, to;
  from << p.startPosition, 0.17;
  to << p.goalPosition, 0.17;
  const Eigen::Vector4d d = to - from;
  piece.coefficients.row(0) = from.transpose();
  piece.coefficients.row(3) = 10.0 * d.transpose() / std::pow(kT, 3);
  piece.coefficients.row(4) = -15.0 * d.transpose() / std::pow(kT, 4);
  piece.coefficients.row(5) = 6.0 * d.transpose() / std::pow(kT, 5);
  return PiecewiseTrajectory({piece});
}

// A sphere moving along +y whose centre crosses the flight line (y = 1) at scene time `tCross`,
// at the x the robot has then (`atX`) and height z.
DynamicObstacle crosser(double radius, double speed, double tCross, double atX, double z = 1.2) {
  DynamicObstacle o;
  o.name = "crosser";
  o.radius = radius;
  o.motion.start = Eigen::Vector3d(atX, 1.0 - speed * tCross, z);
  o.motion.velocity = Eigen::Vector3d(0.0, speed, 0.0);
  return o;
}

BodyPose poseOf(const PiecewiseTrajectory& traj, double t) {
  BodyPose pose;
  const Eigen::Vector4d s = traj.evaluate(t);
  pose.position = s.head<3>();
  pose.radius = s(3);
  pose.rotation = attitudeFromAcceleration(traj.evaluate(t, 2).head<3>(), 0.0);
  return pose;
}

TEST(MovingObstacleVerification, AContactBetweenTwoPosesIsCaught) {
  // Robot at x = 3 at t = 4 s; the obstacle flashes across at 400 m/s midway between the poses
  // at 4.000 and 4.005 s, touching the body for about 1 ms.
  const double tHit = 4.0025;
  PlanningProblem p = problemIn(room({}));
  const PiecewiseTrajectory traj = flight(p);
  const DynamicObstacle fast = crosser(0.05, 400.0, tHit, traj.evaluate(tHit).x());
  p = problemIn(room({fast}));
  // The verified poses follow the sampling rule (5 ms apart at this speed): none of them touches.
  const VerificationOptions options;
  const MovingObstacleFclChecker oracle({fast}, p.collision.checker->shape());
  for (double t = 0.0; t <= kT; t += options.maxStep)
    EXPECT_FALSE(oracle.firstContact(poseOf(traj, t), t)) << t;
  // A fine oracle finds the contact, and it is short.
  double first = -1.0, last = -1.0;
  for (double t = 3.99; t < 4.01; t += 1e-6)
    if (oracle.firstContact(poseOf(traj, t), t)) {
      if (first < 0) first = t;
      last = t;
    }
  ASSERT_GT(first, 0.0);
  EXPECT_LT(last - first, 2e-3);
  const VerificationResult v = verifyTrajectory(p, traj, options);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.failedCheck, "moving_obstacles") << v.message;
  EXPECT_LE(v.time, first);
  EXPECT_GE(v.time, first - options.maxStep);
  EXPECT_NE(v.message.find("obstacle crosser"), std::string::npos) << v.message;
}

TEST(MovingObstacleVerification, AnObstacleCrossingBehindTheRobotIsNotFlagged) {
  const PiecewiseTrajectory traj = flight(problemIn(room({})));
  // Crossing x = 3 at t = 6 s, when the robot is 1.6 m past it: free.
  const VerificationResult behind = verifyTrajectory(problemIn(room({crosser(0.2, 1.0, 6.0, 3.0)})), traj);
  EXPECT_TRUE(behind.passed) << behind.message;
  // The same obstacle two seconds earlier meets the robot at x = 3.
  const VerificationResult ahead = verifyTrajectory(problemIn(room({crosser(0.2, 1.0, 4.0, 3.0)})), traj);
  EXPECT_EQ(ahead.failedCheck, "moving_obstacles") << ahead.message;
  EXPECT_NEAR(ahead.position.x(), 3.0, 0.6);
}

TEST(MovingObstacleVerification, ThePayloadIsCheckedAgainstMovingShapes) {
  // A small sphere at payload height (0.9 m), under the ring (bottom at 1.15 m).
  const DynamicObstacle low = crosser(0.08, 0.5, 4.0, 3.0, 0.9);
  const PiecewiseTrajectory traj = flight(problemIn(room({})));
  const VerificationResult carrying = verifyTrajectory(problemIn(room({low}), true), traj);
  EXPECT_EQ(carrying.failedCheck, "moving_obstacles") << carrying.message;
  EXPECT_NE(carrying.message.find("payload"), std::string::npos) << carrying.message;
  const VerificationResult bare = verifyTrajectory(problemIn(room({low})), traj);
  EXPECT_TRUE(bare.passed) << bare.message;
}

TEST(MovingObstacleVerification, ObstaclesAreEvaluatedAtSceneTime) {
  // Crossing at scene time 14 s: the robot is there then only when it started at 10 s.
  const DynamicObstacle late = crosser(0.2, 1.0, 14.0, 3.0);
  PlanningProblem p = problemIn(room({late}));
  const PiecewiseTrajectory traj = flight(p);
  EXPECT_TRUE(verifyTrajectory(p, traj).passed);
  p.startTimeS = 10.0;
  EXPECT_EQ(verifyTrajectory(p, traj).failedCheck, "moving_obstacles");
}

TEST(MovingObstacleVerification, TheEarlierOfAStaticAndAMovingContactIsReported) {
  // A static pillar at x = 4.5 (met at about t = 5.6 s) and a crosser at x = 3 (t = 4 s).
  auto scene = std::make_shared<Scene>(*room({crosser(0.2, 1.0, 4.0, 3.0)}));
  Primitive pillar;
  pillar.kind = Primitive::Kind::Cylinder;
  pillar.centre = Eigen::Vector3d(4.5, 1.0, 1.0);
  pillar.radius = 0.2;
  pillar.height = 2.0;
  scene->primitives.push_back(pillar);
  scene->octree = rasterisePrimitives(scene->primitives, scene->bounds, scene->resolution);
  const PlanningProblem p = problemIn(scene);
  EXPECT_EQ(verifyTrajectory(p, flight(p)).failedCheck, "moving_obstacles");
  // A crosser met at the goal (t = 8 s), after the pillar: the pillar is reported; alone, the
  // crosser would be.
  const DynamicObstacle atGoal = crosser(0.2, 1.0, 8.0, 5.0);
  auto later = std::make_shared<Scene>(*scene);
  later->dynamicObstacles = {atGoal};
  const PlanningProblem q = problemIn(later);
  EXPECT_EQ(verifyTrajectory(q, flight(q)).failedCheck, "collision");
  const PlanningProblem alone = problemIn(room({atGoal}));
  EXPECT_EQ(verifyTrajectory(alone, flight(alone)).failedCheck, "moving_obstacles");
}

}  // namespace
}  // namespace morphplan
