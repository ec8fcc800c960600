#include "plugins/frontends/astar_motion_checker.h"

#include <algorithm>
#include <cmath>

#include "state_spaces/clearance_sweep.h"

namespace morphplan {

using Vec4 = Eigen::Vector4d;

namespace {

/** Clearance above safety margin + this is bounded, not computed exactly, in the sweeps, m. */
constexpr double kSweepSkipAboveMargin = 0.05;

}  // namespace

AStarMotionChecker::AStarMotionChecker(const PlanningProblem& problem, int checkNum)
    : problem_(problem),
      exact_(*problem.collision.clearance),
      sweep_(*problem.collision.clearance),
      extent_(BodyExtent::of(exact_)),
      bounds_(problem.scene->bounds),
      checkNum_(checkNum) {
  // Sweeps only need the clearance exactly near the margin: above it a lower bound just
  // shortens their steps, and the cheap bounds (one or three field queries instead of dozens)
  // hold much more often at a lower threshold. Validity is unchanged: a bound above the
  // threshold (>= margin) proves the pose clear.
  sweep_.setSkipMargin(std::min(sweep_.skipMargin(), problem.safetyMargin + kSweepSkipAboveMargin));
}

double AStarMotionChecker::stateClearance(const Vec4& s) const {
  if (!extent_.inside(bounds_, s.head<3>(), s[3])) return -1e9;
  return sweep_.clearance(s.head<3>(), s[3]);
}

bool AStarMotionChecker::stateFree(const Vec4& s) const {
  return extent_.inside(bounds_, s.head<3>(), s[3]) &&
         sweep_.clearAbove(s.head<3>(), s[3], problem_.safetyMargin);
}

double AStarMotionChecker::exactStateClearance(const Eigen::Vector3d& p, double r) const {
  if (!extent_.inside(bounds_, p, r)) return -1e9;
  return exact_.clearance(p, r);
}

bool AStarMotionChecker::primitiveFree(const Vec4& p0, const Vec4& v0, const Vec4& u, double tau,
                                       const Vec4& v1, double startClr, double& endClr) const {
  // Velocity is linear along a primitive, so its norm peaks at an end.
  const double speed =
      std::max(v0.head<3>().norm(), v1.head<3>().norm()) + std::max(std::abs(v0[3]), std::abs(v1[3]));
  const SweepResult sw = sweepClearance(
      sweep_, problem_.safetyMargin, speed * tau, checkNum_, startClr,
      [&](double s, Eigen::Vector3d& p, double& r) {
        const double t = s * tau;
        const Vec4 x = p0 + v0 * t + 0.5 * u * t * t;
        p = x.head<3>();
        r = x[3];
      },
      [&](const Eigen::Vector3d& p, double r) { return extent_.slack(bounds_, p, r); });
  endClr = sw.endClearance;
  return sw.valid;
}

bool AStarMotionChecker::cubicFree(const Vec4& p0, const Vec4& v0, const Vec4& c2, const Vec4& c3, double T,
                                   double startClr) const {
  const double speed = problem_.limits.maxVel + problem_.limits.maxRadiusRate;
  const SweepResult sw = sweepClearance(
      sweep_, problem_.safetyMargin, speed * T, checkNum_, startClr,
      [&](double s, Eigen::Vector3d& p, double& r) {
        const double t = s * T;
        const Vec4 x = p0 + v0 * t + c2 * t * t + c3 * t * t * t;
        p = x.head<3>();
        r = x[3];
      },
      [&](const Eigen::Vector3d& p, double r) { return extent_.slack(bounds_, p, r); });
  return sw.valid;
}

bool AStarMotionChecker::segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) const {
  const double len = (b - a).norm();
  const SweepResult sw = sweepClearance(
      sweep_, problem_.safetyMargin, len, checkNum_, -1.0,
      [&](double s, Eigen::Vector3d& q, double& radius) {
        q = a + s * (b - a);
        radius = r;
      },
      [&](const Eigen::Vector3d& q, double radius) { return extent_.slack(bounds_, q, radius); });
  return sw.valid;
}

}  // namespace morphplan
