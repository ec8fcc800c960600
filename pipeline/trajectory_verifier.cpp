#include "pipeline/trajectory_verifier.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>

#include "core/flatness.h"

namespace morphplan {
namespace {

std::string where(double t, const Eigen::Vector3d& p) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "t = %.3f s, p = (%.3f, %.3f, %.3f)", t, p.x(), p.y(), p.z());
  return buf;
}

}  // namespace

VerificationResult verifyTrajectory(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory,
                                    const VerificationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  VerificationResult res;
  auto fail = [&](const std::string& check, double t, const Eigen::Vector3d& p, const std::string& detail) {
    res.passed = false;
    res.failedCheck = check;
    res.time = t;
    res.position = p;
    res.message = check + (detail.empty() ? "" : " (" + detail + ")") + " at " + where(t, p);
  };
  auto finish = [&] {
    res.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  if (trajectory.empty()) {
    fail("empty", 0.0, problem.startPosition, "no trajectory");
    return finish();
  }
  const double T = trajectory.duration();
  const Eigen::Vector4d s0 = trajectory.evaluate(0.0), s1 = trajectory.evaluate(T);
  if ((s0.head<3>() - problem.startPosition).norm() > options.endpointTolerance) {
    fail("endpoint", 0.0, s0.head<3>(), "does not start at the start");
    return finish();
  }
  if ((s1.head<3>() - problem.goalPosition).norm() > options.endpointTolerance) {
    fail("endpoint", T, s1.head<3>(), "does not end at the goal");
    return finish();
  }
  const double tol = 1.0 + options.dynamicTolerance;
  const DynamicLimits& L = problem.limits;
  const double lo = problem.lowerRadius() - options.radiusTolerance;
  const double hi = problem.upperRadius() + options.radiusTolerance;
  const bool radiusFree = problem.radiusMode == RadiusMode::Adaptive;
  const FclCollisionChecker* checker = problem.collision.checker.get();
  char detail[96];

  // Pass 1: the dense samples and every dynamic check, up to the first dynamic failure.
  struct Pose {
    double t;
    BodyPose body;
  };
  std::vector<Pose> poses;
  poses.reserve(static_cast<std::size_t>(T / options.maxStep) + 2);
  bool dynamicFailed = false;
  std::string dynCheck, dynDetail;
  double dynTime = 0.0;
  Eigen::Vector3d dynPos = Eigen::Vector3d::Zero();
  auto dynamicFailure = [&](const char* check, double tf, const Eigen::Vector3d& p) {
    dynamicFailed = true;
    dynCheck = check;
    dynDetail = detail;
    dynTime = tf;
    dynPos = p;
  };
  double t = 0.0;
  while (true) {
    const Eigen::Vector4d s = trajectory.evaluate(t), v = trajectory.evaluate(t, 1),
                          a = trajectory.evaluate(t, 2);
    const Eigen::Vector3d p = s.head<3>();
    const double speed = v.head<3>().norm(), acc = a.head<3>().norm();
    if (speed > L.maxVel * tol) {
      std::snprintf(detail, sizeof(detail), "speed %.3f > %.3f m/s", speed, L.maxVel);
      dynamicFailure("max_vel", t, p);
      break;
    }
    if (acc > L.maxAcc * tol) {
      std::snprintf(detail, sizeof(detail), "acceleration %.3f > %.3f m/s^2", acc, L.maxAcc);
      dynamicFailure("max_acc", t, p);
      break;
    }
    if (s(3) < lo || s(3) > hi) {
      std::snprintf(detail, sizeof(detail), "radius %.4f outside [%.4f, %.4f] m", s(3), problem.lowerRadius(),
                    problem.upperRadius());
      dynamicFailure("radius_range", t, p);
      break;
    }
    if (radiusFree && std::abs(v(3)) > L.maxRadiusRate * tol) {
      std::snprintf(detail, sizeof(detail), "radius rate %.3f > %.3f m/s", std::abs(v(3)), L.maxRadiusRate);
      dynamicFailure("max_radius_rate", t, p);
      break;
    }
    if (radiusFree && std::abs(a(3)) > L.maxRadiusAcc * tol) {
      std::snprintf(detail, sizeof(detail), "radius acceleration %.3f > %.3f m/s^2", std::abs(a(3)),
                    L.maxRadiusAcc);
      dynamicFailure("max_radius_acc", t, p);
      break;
    }
    Pose pose;
    pose.t = t;
    pose.body.position = p;
    pose.body.radius = s(3);
    pose.body.rotation = attitudeFromAcceleration(a.head<3>(), options.yaw);
    poses.push_back(pose);
    if (t >= T) break;
    const double step = std::min(options.maxStep, options.maxTravel / std::max(speed, 1e-9));
    t = std::min(T, t + step);
  }

  // Pass 2: the first colliding pose before the first dynamic failure (a sample's dynamic
  // checks come before its collision check, as in one combined sweep).
  if (checker) {
    const std::size_t n = poses.size();
    const BodyShape& shape = checker->shape();
    const double halfHeight = 0.5 * shape.height;
    double payloadRadius = 0.0;
    if (shape.payload) {
      const Payload& pl = *shape.payload;
      payloadRadius = pl.offset.norm() + (pl.shape == Payload::Shape::Box
                                              ? 0.5 * pl.size.norm()
                                              : std::hypot(0.5 * pl.size.x(), 0.5 * pl.size.z()));
    }
    // Bound on how far any body point of pose j lies from the body of reference pose m.
    auto spread = [&](std::size_t j, std::size_t m) {
      const BodyPose& a = poses[j].body;
      const BodyPose& b = poses[m].body;
      const double rho = std::max(std::hypot(a.radius, halfHeight), payloadRadius);
      return (a.position - b.position).norm() + (a.rotation - b.rotation).norm() * rho +
             std::max(0.0, a.radius - b.radius);
    };
    std::vector<std::unique_ptr<FclCollisionChecker>> inflated;
    std::vector<double> levels;
    if (problem.scene) {
      for (double delta : options.windowInflations) {
        if (!(delta > 0.0)) continue;
        BodyShape grown = shape;
        grown.height += 2.0 * delta;
        if (grown.payload) {
          Payload& pl = *grown.payload;
          if (pl.shape == Payload::Shape::Box) {
            pl.size.array() += 2.0 * delta;
          } else {
            pl.size.x() += 2.0 * delta;
            pl.size.z() += 2.0 * delta;
          }
        }
        inflated.push_back(std::make_unique<FclCollisionChecker>(*problem.scene, grown));
        levels.push_back(delta);
      }
    }
    // Earliest colliding pose in [begin, end) at inflation level `level` (levels.size(): exact).
    std::function<std::ptrdiff_t(std::size_t, std::size_t, std::size_t)> first =
        [&](std::size_t begin, std::size_t end, std::size_t level) -> std::ptrdiff_t {
      auto exact = [&](std::size_t j) {
        ++res.fclQueries;
        return checker->inCollision(poses[j].body);
      };
      if (level >= levels.size()) {
        for (std::size_t j = begin; j < end; ++j)
          if (exact(j)) return static_cast<std::ptrdiff_t>(j);
        return -1;
      }
      const double delta = levels[level];
      std::size_t i = begin;
      while (i < end) {
        // Reference near the middle of the window: move it forward by up to delta / 2, and
        // keep it only if every pose before it is within delta of it.
        std::size_t m = i;
        while (m + 1 < end && spread(m + 1, i) <= 0.5 * delta) ++m;
        for (std::size_t j = i; j < m; ++j)
          if (spread(j, m) > delta) {
            m = i;
            break;
          }
        std::size_t e = m + 1;
        while (e < end && spread(e, m) <= delta) ++e;
        if (e - i < 2) {
          if (exact(i)) return static_cast<std::ptrdiff_t>(i);
          i = e;
          continue;
        }
        BodyPose grown = poses[m].body;
        grown.radius += delta;
        ++res.fclQueries;
        if (inflated[level]->inCollision(grown)) {
          const std::ptrdiff_t hit = first(i, e, level + 1);
          if (hit >= 0) return hit;
        }
        i = e;
      }
      return -1;
    };
    const std::ptrdiff_t hit = first(0, n, 0);
    res.posesChecked = hit >= 0 ? static_cast<std::size_t>(hit) + 1 : n;
    if (hit >= 0) {
      const Pose& pose = poses[static_cast<std::size_t>(hit)];
      const bool payload = checker->payloadInCollision(pose.body);
      fail(payload ? "payload_collision" : "collision", pose.t, pose.body.position,
           payload ? "payload" : "body");
      return finish();
    }
  }
  if (dynamicFailed) {
    fail(dynCheck, dynTime, dynPos, dynDetail);
    return finish();
  }
  res.passed = true;
  return finish();
}

}  // namespace morphplan
