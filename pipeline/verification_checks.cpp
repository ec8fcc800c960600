#include "pipeline/verification_checks.h"

#include <cmath>
#include <cstdio>

#include "pipeline/moving_obstacle_sweep.h"
#include "pipeline/trajectory_verifier.h"

namespace morphplan {
namespace {

template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), fmt, args...);
  return buf;
}

double limitFactor(const VerificationInput& in) {
  return 1.0 + in.options.dynamicTolerance;
}

// A radius rate or acceleration is only limited where the radius may change.
bool radiusFree(const VerificationInput& in) {
  return in.problem.radiusMode == RadiusMode::Adaptive;
}

std::optional<CheckFailure> notEmpty(const VerificationInput& in) {
  if (!in.trajectory.empty()) return std::nullopt;
  return CheckFailure{0.0, in.problem.startPosition, "no trajectory"};
}

std::optional<CheckFailure> endpoints(const VerificationInput& in) {
  const double T = in.trajectory.duration();
  const Eigen::Vector4d s0 = in.trajectory.evaluate(0.0), s1 = in.trajectory.evaluate(T);
  if ((s0.head<3>() - in.problem.startPosition).norm() > in.options.endpointTolerance)
    return CheckFailure{0.0, s0.head<3>(), "does not start at the start"};
  if ((s1.head<3>() - in.problem.goalPosition).norm() > in.options.endpointTolerance)
    return CheckFailure{T, s1.head<3>(), "does not end at the goal"};
  return std::nullopt;
}

bool maxVel(const VerificationInput& in, const TrajectorySample& x, std::string& detail) {
  const double speed = x.v.head<3>().norm(), limit = in.problem.limits.maxVel;
  if (!(speed > limit * limitFactor(in))) return true;
  detail = format("speed %.3f > %.3f m/s", speed, limit);
  return false;
}

bool maxAcc(const VerificationInput& in, const TrajectorySample& x, std::string& detail) {
  const double acc = x.a.head<3>().norm(), limit = in.problem.limits.maxAcc;
  if (!(acc > limit * limitFactor(in))) return true;
  detail = format("acceleration %.3f > %.3f m/s^2", acc, limit);
  return false;
}

bool radiusRange(const VerificationInput& in, const TrajectorySample& x, std::string& detail) {
  const double lo = in.problem.lowerRadius(), hi = in.problem.upperRadius(), tol = in.options.radiusTolerance;
  if (!(x.s(3) < lo - tol || x.s(3) > hi + tol)) return true;
  detail = format("radius %.4f outside [%.4f, %.4f] m", x.s(3), lo, hi);
  return false;
}

bool maxRadiusRate(const VerificationInput& in, const TrajectorySample& x, std::string& detail) {
  const double rate = std::abs(x.v(3)), limit = in.problem.limits.maxRadiusRate;
  if (!(radiusFree(in) && rate > limit * limitFactor(in))) return true;
  detail = format("radius rate %.3f > %.3f m/s", rate, limit);
  return false;
}

bool maxRadiusAcc(const VerificationInput& in, const TrajectorySample& x, std::string& detail) {
  const double acc = std::abs(x.a(3)), limit = in.problem.limits.maxRadiusAcc;
  if (!(radiusFree(in) && acc > limit * limitFactor(in))) return true;
  detail = format("radius acceleration %.3f > %.3f m/s^2", acc, limit);
  return false;
}

bool payloadFree(const FclCollisionChecker& checker, const BodyPose& pose, std::string& detail) {
  if (!checker.payloadInCollision(pose)) return true;
  detail = "payload";
  return false;
}

bool bodyFree(const FclCollisionChecker& checker, const BodyPose& pose, std::string& detail) {
  if (!checker.inCollision(pose)) return true;
  detail = "body";
  return false;
}

}  // namespace

const std::vector<VerificationCheck>& verificationChecks() {
  static const std::vector<VerificationCheck> checks{
      {"empty", notEmpty},
      {"endpoint", endpoints},
      {"max_vel", maxVel},
      {"max_acc", maxAcc},
      {"radius_range", radiusRange},
      {"max_radius_rate", maxRadiusRate},
      {"max_radius_acc", maxRadiusAcc},
      // The payload first: a pose where both collide is reported as the payload's.
      {"payload_collision", payloadFree},
      {"collision", bodyFree},
      // Body and payload against the moving shapes, swept in time between the poses.
      {"moving_obstacles", firstMovingObstacleContact},
  };
  return checks;
}

std::vector<std::string> verificationCheckNames() {
  std::vector<std::string> names;
  for (const VerificationCheck& check : verificationChecks()) names.emplace_back(check.name);
  return names;
}

}  // namespace morphplan
