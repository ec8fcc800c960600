#pragma once
// The independent path verification of the front-end tests (scenes, the robot and problems
// come from tests/factory/).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/frontend_result.h"
#include "core/robot_model.h"
#include "core/scene.h"
#include "plugins/api/planning_problem.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan::test {

/** A free stretch of the corridor along y = 0 of configs/maps/geb079.bt (z = 1 m). */
inline const Eigen::Vector3d kGebStart(-6.0, 0.0, 1.0);
inline const Eigen::Vector3d kGebGoal(8.0, 0.0, 1.0);

/** Position, radius, velocity and acceleration at time t of a waypoint path: cubic Hermite
 *  between waypoints with known velocities (exact for the A*'s constant-acceleration primitives
 *  and cubic shots), linear otherwise. */
struct PathSample {
  Eigen::Vector4d x = Eigen::Vector4d::Zero(), v = Eigen::Vector4d::Zero(), a = Eigen::Vector4d::Zero();
};

inline PathSample samplePath(const Waypoint& w0, const Waypoint& w1, double s) {
  Eigen::Vector4d p0, p1, v0, v1;
  p0 << w0.p, w0.r;
  p1 << w1.p, w1.r;
  v0 << w0.v, w0.vr;
  v1 << w1.v, w1.vr;
  PathSample out;
  const double T = w1.t - w0.t;
  if (!(w0.hasVelocity && w1.hasVelocity) || T <= 0.0) {
    out.x = p0 + s * (p1 - p0);
    return out;
  }
  const double s2 = s * s, s3 = s2 * s;
  out.x =
      (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * T * v0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * T * v1;
  out.v = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * T * v0 + (-6 * s2 + 6 * s) * p1 +
           (3 * s2 - 2 * s) * T * v1) /
          T;
  out.a = ((12 * s - 6) * p0 + (6 * s - 4) * T * v0 + (-12 * s + 6) * p1 + (6 * s - 2) * T * v1) / (T * T);
  return out;
}

/** Result of the independent re-check. */
struct Verification {
  bool collisionFree = true, withinLimits = true, radiusInRange = true;
  std::string detail;
  double minRadius = 1e9;
  std::size_t poses = 0;
};

/** Re-checks a path with the exact FCL checker at <= 2 cm steps (full body and payload), and the
 *  limits where velocities are known. */
inline Verification verifyPath(const PlanningProblem& problem, const std::vector<Waypoint>& wps) {
  Verification out;
  const double tol = 1e-6;
  const double lo = problem.lowerRadius(), hi = problem.upperRadius();
  for (std::size_t i = 0; i + 1 < wps.size(); ++i) {
    const Waypoint &a = wps[i], &b = wps[i + 1];
    if (b.t < a.t - 1e-12) {
      out.withinLimits = false;
      out.detail = "time decreases at waypoint " + std::to_string(i + 1);
    }
    // Upper bound of the segment length, for the step count.
    double length = (b.p - a.p).norm() + std::abs(b.r - a.r);
    if (a.hasVelocity && b.hasVelocity) length += (a.v.norm() + b.v.norm()) * (b.t - a.t);
    const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.02)));
    for (int k = 0; k <= steps; ++k) {
      const PathSample ps = samplePath(a, b, static_cast<double>(k) / steps);
      BodyPose pose;
      pose.position = ps.x.head<3>();
      pose.radius = ps.x[3];
      out.minRadius = std::min(out.minRadius, ps.x[3]);
      ++out.poses;
      if (ps.x[3] < lo - 1e-6 || ps.x[3] > hi + 1e-6) {
        out.radiusInRange = false;
        out.detail = "radius " + std::to_string(ps.x[3]) + " outside the mode's range";
      }
      if (out.collisionFree && problem.collision.checker->inCollision(pose)) {
        out.collisionFree = false;
        out.detail = "collision at (" + std::to_string(pose.position.x()) + ", " +
                     std::to_string(pose.position.y()) + ", " + std::to_string(pose.position.z()) +
                     ") r=" + std::to_string(pose.radius);
      }
      if (a.hasVelocity && b.hasVelocity) {
        const auto& L = problem.limits;
        if (ps.v.head<3>().norm() > L.maxVel * (1 + 1e-3) + tol ||
            ps.a.head<3>().norm() > L.maxAcc * (1 + 1e-3) + tol ||
            std::abs(ps.v[3]) > L.maxRadiusRate * (1 + 1e-3) + tol ||
            std::abs(ps.a[3]) > L.maxRadiusAcc * (1 + 1e-3) + tol) {
          if (out.withinLimits)
            out.detail = "limit exceeded at t=" + std::to_string(a.t + (b.t - a.t) * k / steps) +
                         " |v|=" + std::to_string(ps.v.head<3>().norm()) +
                         " |a|=" + std::to_string(ps.a.head<3>().norm()) + " vr=" + std::to_string(ps.v[3]) +
                         " ar=" + std::to_string(ps.a[3]);
          out.withinLimits = false;
        }
      }
    }
  }
  return out;
}

}  // namespace morphplan::test
