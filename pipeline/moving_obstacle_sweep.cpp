#include "pipeline/moving_obstacle_sweep.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "collision/moving_obstacle_fcl.h"
#include "core/flatness.h"
#include "pipeline/trajectory_verifier.h"

namespace morphplan {
namespace {

// Shortest interval the halving goes down to, s; a grown contact still there is a near contact.
constexpr double kMinStepS = 1e-6;

BodyShape bodyShapeOf(const PlanningProblem& problem) {
  if (problem.collision.checker) return problem.collision.checker->shape();
  BodyShape shape;
  if (problem.robot) shape.height = problem.robot->height();
  shape.payload = problem.payload;
  return shape;
}

struct Sweep {
  const VerificationInput& in;
  const MovingObstacleFclChecker& fcl;
  SweptBody body;
  double tolerance;

  BodyPose poseAt(double t) const {
    BodyPose pose;
    const Eigen::Vector4d s = in.trajectory.evaluate(t);
    pose.position = s.head<3>();
    pose.radius = s(3);
    pose.rotation = attitudeFromAcceleration(in.trajectory.evaluate(t, 2).head<3>(), in.options.yaw);
    return pose;
  }

  std::string name(const MovingObstacleFclChecker::Contact& c) const {
    return std::string(c.payload ? "payload" : "body") + ", obstacle " + fcl.obstacles()[c.obstacle].name;
  }

  // [a, b] inside one piece, body sweep bound `sweep` over it: the earliest failure in it.
  std::optional<CheckFailure> interval(const BodyPose& pose, double a, double b, double sweep) const {
    const double dt = b - a, sceneT = in.problem.startTimeS + a;
    const double margin = sweep + fcl.maxObstacleSpeed() * dt;
    if (!std::isfinite(margin))
      return CheckFailure{a, pose.position,
                          "attitude not bounded between poses: the sweep cannot be cleared"};
    const MovingObstacleFclChecker::Contact grown = fcl.firstContact(pose, sceneT, margin);
    if (!grown) return std::nullopt;
    if (const MovingObstacleFclChecker::Contact exact = fcl.firstContact(pose, sceneT, 0.0))
      return CheckFailure{a, pose.position, name(exact)};
    if (margin <= tolerance || dt <= kMinStepS) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), ", within %.1f mm between t = %.4f and %.4f s, swept check",
                    1e3 * margin, a, b);
      return CheckFailure{a, pose.position, name(grown) + buf};
    }
    const double mid = 0.5 * (a + b);
    const PieceTime at = pieceTimeAt(in.trajectory, a);
    const TrajectoryPiece& piece = in.trajectory.pieces()[at.piece];
    const double firstSweep = sweptDistanceBound(piece, at.local, mid - a, in.options.yaw, body);
    if (auto f = interval(pose, a, mid, firstSweep)) return f;
    const double secondSweep = sweptDistanceBound(piece, at.local + (mid - a), b - mid, in.options.yaw, body);
    return interval(poseAt(mid), mid, b, secondSweep);
  }
};

}  // namespace

std::optional<CheckFailure> firstMovingObstacleContact(const VerificationInput& in,
                                                       const CheckedPoses& poses) {
  if (!in.problem.scene || in.problem.scene->dynamicObstacles.empty() || poses.poses.empty())
    return std::nullopt;
  const MovingObstacleFclChecker fcl(in.problem.scene->dynamicObstacles, bodyShapeOf(in.problem));
  // Without a body sweep tolerance the verifier checks poses only; the time sweep still needs a
  // floor to stop halving at.
  const Sweep sweep{in, fcl, poses.body, std::max(in.options.sweepTolerance, 1e-4)};
  for (std::size_t j = 0; j < poses.poses.size(); ++j) {
    const double a = poses.times[j];
    const double b = j + 1 < poses.times.size() ? poses.times[j + 1] : a;
    const double bodySweep = in.options.sweepTolerance > 0.0 ? poses.sweeps[j] : 0.0;
    if (auto failure = sweep.interval(poses.poses[j], a, b, bodySweep)) return failure;
  }
  return std::nullopt;
}

}  // namespace morphplan
