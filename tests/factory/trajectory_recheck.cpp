#include "tests/factory/trajectory_recheck.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/flatness.h"

namespace morphplan::test {

namespace {

constexpr double kLimitTolerance = 0.05;
constexpr double kRadiusTolerance = 1e-3;
constexpr double kEndpointTolerance = 1e-3;
constexpr double kMaxStep = 0.005;

std::string where(double t, const Eigen::Vector4d& s) {
  std::ostringstream os;
  os.precision(4);
  os << " at t = " << t << " s, p = (" << s(0) << ", " << s(1) << ", " << s(2) << "), r = " << s(3);
  return os.str();
}

/** The first violated check at one sample, or an empty string. */
std::string checkSample(const PlanningProblem& p, const FclCollisionChecker& checker, double t,
                        const Eigen::Vector4d& s, const Eigen::Vector4d& v, const Eigen::Vector4d& a,
                        double yaw) {
  const DynamicLimits& L = p.limits;
  const double k = 1.0 + kLimitTolerance;
  if (!s.allFinite() || !v.allFinite() || !a.allFinite()) return "non-finite state" + where(t, s);
  if (v.head<3>().norm() > L.maxVel * k) return "speed " + std::to_string(v.head<3>().norm()) + where(t, s);
  if (a.head<3>().norm() > L.maxAcc * k)
    return "acceleration " + std::to_string(a.head<3>().norm()) + where(t, s);
  if (std::abs(v(3)) > L.maxRadiusRate * k) return "radius rate " + std::to_string(v(3)) + where(t, s);
  if (std::abs(a(3)) > L.maxRadiusAcc * k) return "radius acceleration " + std::to_string(a(3)) + where(t, s);
  if (s(3) < p.lowerRadius() - kRadiusTolerance || s(3) > p.upperRadius() + kRadiusTolerance)
    return "radius outside the mode's range" + where(t, s);
  BodyPose pose;
  pose.position = s.head<3>();
  pose.radius = s(3);
  pose.rotation = attitudeFromAcceleration(a.head<3>(), yaw);
  if (checker.inCollision(pose))
    return std::string(checker.payloadInCollision(pose) ? "payload" : "body") + " collision" + where(t, s);
  return "";
}

}  // namespace

std::shared_ptr<FclCollisionChecker> independentChecker(const PlanningProblem& problem) {
  BodyShape shape;
  shape.height = problem.robot->height();
  shape.payload = problem.payload;
  return std::make_shared<FclCollisionChecker>(*problem.scene, shape);
}

RecheckResult recheckTrajectory(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory,
                                const FclCollisionChecker& checker, double yaw, double maxTravel) {
  RecheckResult out;
  auto fail = [&](const std::string& what) {
    out.passed = false;
    out.failure = what;
    return out;
  };
  if (trajectory.empty() || !(trajectory.duration() > 0.0)) return fail("empty trajectory");
  const double T = trajectory.duration();
  const Eigen::Vector4d s0 = trajectory.evaluate(0.0), s1 = trajectory.evaluate(T);
  if ((s0.head<3>() - problem.startPosition).norm() > kEndpointTolerance)
    return fail("does not start at the start" + where(0.0, s0));
  if ((s1.head<3>() - problem.goalPosition).norm() > kEndpointTolerance)
    return fail("does not end at the goal" + where(T, s1));
  // A step bounded by time and by travel at the speed limit (checked above at every sample).
  const double step = std::min(kMaxStep, maxTravel / (problem.limits.maxVel * (1.0 + kLimitTolerance)));
  const std::size_t n = static_cast<std::size_t>(std::ceil(T / step));
  for (std::size_t i = 0; i <= n; ++i) {
    const double t = std::min(T, static_cast<double>(i) * step);
    const std::string f = checkSample(problem, checker, t, trajectory.evaluate(t), trajectory.evaluate(t, 1),
                                      trajectory.evaluate(t, 2), yaw);
    ++out.poses;
    if (!f.empty()) return fail(f);
  }
  return out;
}

RecheckResult recheckTrajectory(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory) {
  return recheckTrajectory(problem, trajectory, *problem.collision.checker);
}

}  // namespace morphplan::test
