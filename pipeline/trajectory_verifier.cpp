#include "pipeline/trajectory_verifier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <variant>

#include "core/flatness.h"
#include "pipeline/grouped_collision_search.h"
#include "pipeline/sweep_bound.h"
#include "pipeline/verification_checks.h"

namespace morphplan {
namespace {

std::string where(double t, const Eigen::Vector3d& p) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "t = %.3f s, p = (%.3f, %.3f, %.3f)", t, p.x(), p.y(), p.z());
  return buf;
}

// The body's reach for the sweep bound: half the cylinder height and the payload's farthest point.
SweptBody sweptBodyOf(const PlanningProblem& problem) {
  SweptBody body;
  if (problem.collision.checker) {
    const BodyShape& shape = problem.collision.checker->shape();
    body.halfHeight = 0.5 * shape.height;
    if (shape.payload) {
      const Payload& pl = *shape.payload;
      body.payloadRadius = pl.offset.norm() + (pl.shape == Payload::Shape::Box
                                                   ? 0.5 * pl.size.norm()
                                                   : std::hypot(0.5 * pl.size.x(), 0.5 * pl.size.z()));
    }
  } else if (problem.robot) {
    body.halfHeight = 0.5 * problem.robot->height();
  }
  return body;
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
  // sweeps[j]: bound on the body's motion from pose j to pose j + 1 (sweep_bound.h).
  std::vector<double> sweeps;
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

// Shortest step an interval is refined to, s: bounds the sample count (the sweep bound shrinks
// linearly with the step, so only a body already touching at the tolerance gets here).
constexpr double kMinSweepStepS = 1e-6;

// The time of the sample after the one at t with speed `speed`: at most maxStep and maxTravel of
// travel later and never past the end of t's piece (the sweep bound holds within one piece);
// `sweep` gets the bound on the body's motion over the step. `located` (piece, local time) and
// `d` are where PiecewiseTrajectory::locate put t and the derivatives there (the sample's):
// reused unless the interval starts in the next piece (t a rounding error before its start).
double nextSampleTime(const VerificationInput& in, double t, double speed, const SweptBody& body,
                      std::size_t locatedPiece, double locatedTime, const std::array<Eigen::Vector4d, 6>& d,
                      double& sweep) {
  const PiecewiseTrajectory& trajectory = in.trajectory;
  const VerificationOptions& options = in.options;
  const PieceTime at = pieceTimeAt(trajectory, t);
  double step = std::min(options.maxStep, options.maxTravel / std::max(speed, 1e-9));
  step = std::min(step, std::max(at.remaining, 0.0));
  const bool same = at.piece == locatedPiece && at.local == locatedTime;
  sweep = options.sweepTolerance <= 0.0 ? 0.0
          : same                        ? sweptDistanceBound(d, step, options.yaw, body)
                 : sweptDistanceBound(trajectory.pieces()[at.piece], at.local, step, options.yaw, body);
  const double next = std::min(trajectory.duration(), t + step);
  // A step lost to rounding would repeat the sample forever.
  return next > t ? next : std::nextafter(t, trajectory.duration() + 1.0);
}

BodyPose poseAt(const PiecewiseTrajectory& trajectory, double t, double yaw) {
  BodyPose pose;
  const Eigen::Vector4d s = trajectory.evaluate(t);
  pose.position = s.head<3>();
  pose.radius = s(3);
  pose.rotation = attitudeFromAcceleration(trajectory.evaluate(t, 2).head<3>(), yaw);
  return pose;
}

// The interval [t0, t1] (one piece) resampled so that the body moves at most the sweep tolerance
// between samples (steps halved where the bound is larger, down to kMinSweepStepS; where the
// bound is infinite it stays so and the search reports it). The samples end before t1.
DenseSamples refineInterval(const VerificationInput& in, double t0, double t1, const SweptBody& body) {
  const VerificationOptions& options = in.options;
  const PiecewiseTrajectory& trajectory = in.trajectory;
  DenseSamples out;
  double t = t0;
  while (t < t1) {
    const PieceTime at = pieceTimeAt(trajectory, t);
    const TrajectoryPiece& piece = trajectory.pieces()[at.piece];
    double step = std::min(t1 - t, std::max(at.remaining, 0.0));
    double sweep = sweptDistanceBound(piece, at.local, step, options.yaw, body);
    while (sweep > options.sweepTolerance && std::isfinite(sweep) && step > kMinSweepStepS) {
      step *= 0.5;
      sweep = sweptDistanceBound(piece, at.local, step, options.yaw, body);
    }
    out.times.push_back(t);
    out.poses.push_back(poseAt(trajectory, t, options.yaw));
    out.sweeps.push_back(sweep);
    const double next = t + step;
    t = next > t ? next : std::nextafter(t, t1 + 1.0);
  }
  return out;
}

DenseSamples sampleUntilFailure(const VerificationInput& in) {
  const PiecewiseTrajectory& trajectory = in.trajectory;
  const VerificationOptions& options = in.options;
  const double T = trajectory.duration();
  DenseSamples out;
  out.times.reserve(static_cast<std::size_t>(T / options.maxStep) + 2);
  out.poses.reserve(out.times.capacity());
  out.sweeps.reserve(out.times.capacity());
  const SweptBody body = sweptBodyOf(in.problem);
  double t = 0.0;
  while (true) {
    // One piece lookup and one set of derivatives per sample, shared by the sample checks, the
    // pose and the sweep bound (the same bits as evaluate(t, order)).
    TrajectorySample x;
    x.t = t;
    std::size_t piece = 0;
    double local = 0.0;
    trajectory.locate(t, piece, local);
    const std::array<Eigen::Vector4d, 6> d = pieceDerivatives(trajectory.pieces()[piece], local);
    x.s = d[0];
    x.v = d[1];
    x.a = d[2];
    out.failure = failedSampleCheck(in, x);
    if (out.failure) break;
    BodyPose pose;
    pose.position = x.s.head<3>();
    pose.radius = x.s(3);
    pose.rotation = attitudeFromAcceleration(x.a.head<3>(), options.yaw);
    out.times.push_back(t);
    out.poses.push_back(pose);
    if (t >= T) {
      out.sweeps.push_back(0.0);
      break;
    }
    double sweep = 0.0;
    t = nextSampleTime(in, t, x.v.head<3>().norm(), body, piece, local, d, sweep);
    out.sweeps.push_back(sweep);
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

// Failure at a colliding pose: the first pose check naming the part, else the whole body (the
// search's exact query is the whole shape; the pose checks name its parts).
Failure poseFailure(const FclCollisionChecker& checker, const BodyPose& pose, double t) {
  if (std::optional<Failure> failure = failedPoseCheck(checker, pose, t)) return *failure;
  return Failure{"collision", {t, pose.position, "body"}};
}

// Failure between pose j of `samples` and the next (at time t1), found by `hit`: named by the pose
// checks on the grown body that collided (body or payload).
Failure betweenPosesFailure(const GroupedCollisionSearch& search, const GroupedCollisionSearch::Hit& hit,
                            const DenseSamples& samples, double t1, double tolerance) {
  const auto j = static_cast<std::size_t>(hit.index);
  char detail[200];
  if (std::isfinite(samples.sweeps[j]))
    std::snprintf(detail, sizeof(detail),
                  "within %.1f mm of an obstacle between t = %.4f and %.4f s, swept check", 1e3 * tolerance,
                  samples.times[j], t1);
  else
    std::snprintf(detail, sizeof(detail),
                  "attitude not bounded between t = %.4f and %.4f s (thrust near zero or along the heading): "
                  "the sweep cannot be cleared",
                  samples.times[j], t1);
  std::string check = "collision", part = "body";
  if (hit.sweepLevel >= 0)
    if (std::optional<Failure> named =
            failedPoseCheck(search.sweptChecker(hit.sweepLevel),
                            search.sweptPose(samples.poses[j], hit.sweepLevel), samples.times[j])) {
      check = named->check;
      part = named->at.detail;
    }
  return Failure{check, {samples.times[j], samples.poses[j].position, part + ", " + detail}};
}

// How far after a near contact, s, the coarse poses are searched for the real contact it leads to.
constexpr double kContactLookaheadS = 0.05;

// The first collision along the samples, the bodies between them included: a hit between two
// poses whose sweep exceeds the tolerance is resampled finer (refineInterval) and searched
// again, so the fine sampling is paid for only near obstacles. Counts poses and queries in res.
std::optional<Failure> firstCollisionFailure(const VerificationInput& in, const FclCollisionChecker& checker,
                                             const DenseSamples& samples, VerificationResult& res) {
  const VerificationOptions& options = in.options;
  const GroupedCollisionSearch search(checker, in.problem.scene.get(), options.windowInflations,
                                      options.sweepTolerance);
  const SweptBody body = sweptBodyOf(in.problem);
  std::size_t from = 0;
  while (true) {
    const GroupedCollisionSearch::Hit hit =
        search.firstSweptCollision(samples.poses, samples.sweeps, from, res.fclQueries);
    if (hit.index < 0) {
      res.posesChecked += samples.poses.size() - from;
      return std::nullopt;
    }
    const auto j = static_cast<std::size_t>(hit.index);
    res.posesChecked += j + 1 - from;
    if (!hit.betweenPoses) return poseFailure(checker, samples.poses[j], samples.times[j]);
    const double t1 = j + 1 < samples.times.size() ? samples.times[j + 1] : samples.times[j];
    const double sweep = samples.sweeps[j];
    if (!(sweep > options.sweepTolerance && std::isfinite(sweep) && t1 > samples.times[j]))
      return betweenPosesFailure(search, hit, samples, t1, options.sweepTolerance);
    const DenseSamples fine = refineInterval(in, samples.times[j], t1, body);
    const GroupedCollisionSearch::Hit sub =
        search.firstSweptCollision(fine.poses, fine.sweeps, 0, res.fclQueries);
    // fine.poses[0] is pose j again.
    res.posesChecked += (sub.index < 0 ? fine.poses.size() : static_cast<std::size_t>(sub.index) + 1) - 1;
    if (sub.index >= 0) {
      const auto k = static_cast<std::size_t>(sub.index);
      if (!sub.betweenPoses) return poseFailure(checker, fine.poses[k], fine.times[k]);
      // A near contact is usually the approach to a real one just after it: report that pose
      // when one of the next few is in collision, the near contact otherwise.
      for (std::size_t n = k + 1; n < fine.poses.size(); ++n) {
        ++res.fclQueries;
        if (checker.inCollision(fine.poses[n])) return poseFailure(checker, fine.poses[n], fine.times[n]);
      }
      for (std::size_t n = j + 1; n < samples.poses.size() && samples.times[n] <= t1 + kContactLookaheadS;
           ++n) {
        ++res.fclQueries;
        if (checker.inCollision(samples.poses[n]))
          return poseFailure(checker, samples.poses[n], samples.times[n]);
      }
      return betweenPosesFailure(search, sub, fine, k + 1 < fine.times.size() ? fine.times[k + 1] : t1,
                                 options.sweepTolerance);
    }
    from = j + 1;
  }
}

// The first failure of the moving-obstacle checks over the poses (empty without moving obstacles).
std::optional<Failure> firstMovingFailure(const VerificationInput& in, const DenseSamples& samples) {
  const CheckedPoses poses{samples.times, samples.poses, samples.sweeps, sweptBodyOf(in.problem)};
  std::optional<Failure> first;
  for (const VerificationCheck& check : verificationChecks()) {
    const MovingCheckFn* fn = std::get_if<MovingCheckFn>(&check.run);
    if (!fn) continue;
    if (const std::optional<CheckFailure> at = (*fn)(in, poses); at && (!first || at->t < first->at.t))
      first = Failure{check.name, *at};
  }
  return first;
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
  std::optional<Failure> failure;
  if (const FclCollisionChecker* checker = problem.collision.checker.get())
    failure = firstCollisionFailure(in, *checker, samples, res);
  // The moving shapes over the same poses: a contact before the static one (or before the
  // failing sample) wins; at the same time the static collision, earlier in the table.
  if (std::optional<Failure> moving = firstMovingFailure(in, samples);
      moving && (!failure || moving->at.t < failure->at.t))
    failure = moving;
  return finish(failure ? failure : samples.failure);
}

}  // namespace morphplan
