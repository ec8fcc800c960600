#include "pipeline/trajectory_verifier.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <variant>

#include "core/flatness.h"
#include "pipeline/grouped_collision_search.h"
#include "pipeline/verification_checks.h"

namespace morphplan {
namespace {

std::string where(double t, const Eigen::Vector3d& p) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "t = %.3f s, p = (%.3f, %.3f, %.3f)", t, p.x(), p.y(), p.z());
  return buf;
}

struct Failure {
  std::string check;
  CheckFailure at;
};

// The dense samples (<= maxTravel of travel and <= maxStep apart) up to the first one failing a
// sample check, as poses for the collision checks; `failure` names that sample's first failing
// check (in table order).
struct DenseSamples {
  std::vector<double> times;
  std::vector<BodyPose> poses;
  std::optional<Failure> failure;
};

// The first sample check (in table order) the sample fails.
std::optional<Failure> failedSampleCheck(const VerificationInput& in, const TrajectorySample& x) {
  std::string detail;
  for (const VerificationCheck& check : verificationChecks()) {
    const SampleCheckFn* fn = std::get_if<SampleCheckFn>(&check.run);
    if (fn && !(*fn)(in, x, detail)) return Failure{check.name, {x.t, x.s.head<3>(), detail}};
  }
  return std::nullopt;
}

DenseSamples sampleUntilFailure(const VerificationInput& in) {
  const PiecewiseTrajectory& trajectory = in.trajectory;
  const VerificationOptions& options = in.options;
  const double T = trajectory.duration();
  DenseSamples out;
  out.times.reserve(static_cast<std::size_t>(T / options.maxStep) + 2);
  out.poses.reserve(out.times.capacity());
  double t = 0.0;
  while (true) {
    TrajectorySample x;
    x.t = t;
    x.s = trajectory.evaluate(t);
    x.v = trajectory.evaluate(t, 1);
    x.a = trajectory.evaluate(t, 2);
    out.failure = failedSampleCheck(in, x);
    if (out.failure) break;
    BodyPose pose;
    pose.position = x.s.head<3>();
    pose.radius = x.s(3);
    pose.rotation = attitudeFromAcceleration(x.a.head<3>(), options.yaw);
    out.times.push_back(t);
    out.poses.push_back(pose);
    if (t >= T) break;
    const double step = std::min(options.maxStep, options.maxTravel / std::max(x.v.head<3>().norm(), 1e-9));
    t = std::min(T, t + step);
  }
  return out;
}

// The part named by the first pose check (in table order) that fails at a colliding pose.
std::optional<Failure> failedPoseCheck(const FclCollisionChecker& checker, const BodyPose& pose, double t) {
  std::string detail;
  for (const VerificationCheck& check : verificationChecks()) {
    const PoseCheckFn* fn = std::get_if<PoseCheckFn>(&check.run);
    if (fn && !(*fn)(checker, pose, detail)) return Failure{check.name, {t, pose.position, detail}};
  }
  return std::nullopt;
}

}  // namespace

VerificationResult verifyTrajectory(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory,
                                    const VerificationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  VerificationResult res;
  auto finish = [&](const std::optional<Failure>& failure) {
    res.passed = !failure;
    if (failure) {
      const CheckFailure& at = failure->at;
      res.failedCheck = failure->check;
      res.time = at.t;
      res.position = at.position;
      res.message = failure->check + (at.detail.empty() ? "" : " (" + at.detail + ")") + " at " +
                    where(at.t, at.position);
    }
    res.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  const VerificationInput in{problem, trajectory, options};
  for (const VerificationCheck& check : verificationChecks()) {
    const TrajectoryCheckFn* fn = std::get_if<TrajectoryCheckFn>(&check.run);
    if (!fn) continue;
    if (const std::optional<CheckFailure> at = (*fn)(in)) return finish(Failure{check.name, *at});
  }
  // The first colliding pose before the first sample failing a sample check wins: a sample's
  // sample checks come before its collision checks, as in one combined sweep.
  const DenseSamples samples = sampleUntilFailure(in);
  if (const FclCollisionChecker* checker = problem.collision.checker.get()) {
    const GroupedCollisionSearch search(*checker, problem.scene.get(), options.windowInflations);
    const std::ptrdiff_t hit = search.firstCollision(samples.poses, res.fclQueries);
    res.posesChecked = hit >= 0 ? static_cast<std::size_t>(hit) + 1 : samples.poses.size();
    if (hit >= 0) {
      const std::size_t j = static_cast<std::size_t>(hit);
      std::optional<Failure> failure = failedPoseCheck(*checker, samples.poses[j], samples.times[j]);
      // The search's exact query is the whole shape; the pose checks name its parts.
      if (!failure) failure = Failure{"collision", {samples.times[j], samples.poses[j].position, "body"}};
      return finish(failure);
    }
  }
  return finish(samples.failure);
}

}  // namespace morphplan
