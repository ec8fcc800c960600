#include "pipeline/safe_stop.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "plugins/optimizers/limit_guard.h"

namespace morphplan {
namespace {

using Coeffs12 = Eigen::Matrix<double, 12, 1>;

// Row of the order-th derivative of t^0..t^5 at t.
Eigen::Matrix<double, 1, 6> basis(double t, int order) {
  Eigen::Matrix<double, 1, 6> b = Eigen::Matrix<double, 1, 6>::Zero();
  for (int k = order; k < 6; ++k) {
    double f = 1.0;
    for (int m = 0; m < order; ++m) f *= (k - m);
    b(k) = f * std::pow(t, k - order);
  }
  return b;
}

// One column of the two-piece brake: piece 1 starts at start[0..3] (value and its first three
// derivatives), the joint at T1 is C^4 (snap continuity as well), and piece 2 ends at T2 either
// at rest with a free value (d1 = d2 = d3 = 0) or at `endValue` with d1 = d2 = 0. Twelve
// conditions for the twelve coefficients; nullopt when the system is singular.
std::optional<Coeffs12> solveColumn(const double start[4], std::optional<double> endValue, double T1, double T2) {
  Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Zero();
  Coeffs12 b = Coeffs12::Zero();
  int row = 0;
  for (int k = 0; k < 4; ++k, ++row) {
    A.block<1, 6>(row, 0) = basis(0.0, k);
    b(row) = start[k];
  }
  for (int k = 0; k < 5; ++k, ++row) {
    A.block<1, 6>(row, 0) = basis(T1, k);
    A.block<1, 6>(row, 6) = -basis(0.0, k);
  }
  if (endValue) {
    A.block<1, 6>(row, 6) = basis(T2, 0);
    b(row++) = *endValue;
    for (int k = 1; k < 3; ++k, ++row) A.block<1, 6>(row, 6) = basis(T2, k);
  } else {
    for (int k = 1; k < 4; ++k, ++row) A.block<1, 6>(row, 6) = basis(T2, k);
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 12, 12>> lu(A);
  if (!lu.isInvertible()) return std::nullopt;
  const Coeffs12 c = lu.solve(b);
  if (!((A * c - b).norm() <= 1e-9 * (1.0 + b.norm()))) return std::nullopt;
  return c;
}

// The brake from `s` with piece durations T1, T2: positions at rest wherever they stop, the
// radius at rest at `radiusEnd` (nullopt: wherever its rate brakes to). Empty when singular.
PiecewiseTrajectory brake(const StitchState& s, double r0, double rDot0, double T1, double T2,
                          std::optional<double> radiusEnd) {
  std::vector<TrajectoryPiece> pieces(2);
  pieces[0].duration = T1;
  pieces[1].duration = T2;
  for (int col = 0; col < 4; ++col) {
    const double start[4] = {col < 3 ? s.p(col) : r0, col < 3 ? s.v(col) : rDot0, col < 3 ? s.a(col) : 0.0,
                             col < 3 ? s.j(col) : 0.0};
    const std::optional<Coeffs12> c = solveColumn(start, col < 3 ? std::nullopt : radiusEnd, T1, T2);
    if (!c) return {};
    pieces[0].coefficients.col(col) = c->head<6>();
    pieces[1].coefficients.col(col) = c->tail<6>();
  }
  return PiecewiseTrajectory(std::move(pieces));
}

struct LimitCheck {
  double rLo = 0.0, rHi = 0.0, radiusTolerance = 1e-9;
  DynamicLimits limits;
};

bool withinLimits(const PiecewiseTrajectory& t, const LimitCheck& c, double tolerance) {
  if (t.empty()) return false;
  const TrajectoryExtrema e = trajectoryExtrema(t);
  const double k = 1.0 + tolerance;
  return e.maxSpeed <= k * c.limits.maxVel && e.maxAcc <= k * c.limits.maxAcc &&
         e.maxRadiusRate <= k * c.limits.maxRadiusRate && e.maxRadiusAcc <= k * c.limits.maxRadiusAcc &&
         e.minRadius >= c.rLo - c.radiusTolerance && e.maxRadius <= c.rHi + c.radiusTolerance;
}

// The shortest braking time on the grid (each with a few splits between the pieces) whose brake
// with the radius held at rest is within the limits at `tolerance`; sets T1, T2.
bool findDurations(const StitchState& s, double r0, double rDot0, const LimitCheck& c, const SafeStopOptions& o,
                   double tolerance, double& T1, double& T2) {
  for (double T = o.minDurationS; T <= o.maxDurationS * (1.0 + 1e-12); T *= o.durationGrowth)
    for (const double f : {0.5, 0.3, 0.7, 0.15}) {
      if (withinLimits(brake(s, r0, rDot0, f * T, (1.0 - f) * T, std::nullopt), c, tolerance)) {
        T1 = f * T;
        T2 = (1.0 - f) * T;
        return true;
      }
    }
  return false;
}

// The smallest sampled upright clearance along the trajectory, m (+inf without a model).
double sampledClearance(const PlanningProblem& problem, const PiecewiseTrajectory& t) {
  if (!problem.collision.clearance) return std::numeric_limits<double>::infinity();
  double lowest = std::numeric_limits<double>::infinity();
  const int n = 40;
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector4d x = t.evaluate(t.duration() * i / n);
    lowest = std::min(lowest, problem.collision.clearance->clearance(x.head<3>(), x(3)));
  }
  return lowest;
}

// The held-radius brake, or the brake shrinking as far towards r_min as the limits allow in
// the same time (bisection: each limit is linear in the end radius, so the feasible set is an
// interval), whichever keeps the larger sampled clearance.
PiecewiseTrajectory chooseRadius(const PlanningProblem& problem, const StitchState& s, double r0, double rDot0,
                                 double T1, double T2, const LimitCheck& c, double tolerance) {
  PiecewiseTrajectory held = brake(s, r0, rDot0, T1, T2, std::nullopt);
  if (problem.radiusMode != RadiusMode::Adaptive) return held;
  const double restHeld = held.evaluate(held.duration())(3);
  auto shrunk = [&](double delta) { return brake(s, r0, rDot0, T1, T2, restHeld - delta); };
  if (!withinLimits(shrunk(0.0), c, tolerance)) return held;
  double lo = 0.0, hi = std::max(0.0, restHeld - c.rLo);
  if (withinLimits(shrunk(hi), c, tolerance)) {
    lo = hi;
  } else {
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (withinLimits(shrunk(mid), c, tolerance) ? lo : hi) = mid;
    }
  }
  PiecewiseTrajectory small = shrunk(lo);
  return sampledClearance(problem, small) >= sampledClearance(problem, held) ? small : held;
}

}  // namespace

SafeStopResult planSafeStop(const PlanningProblem& problem, const StitchState& start) {
  return planSafeStop(problem, start, SafeStopOptions{});
}

SafeStopResult planSafeStop(const PlanningProblem& problem, const StitchState& start,
                            const SafeStopOptions& options) {
  SafeStopResult result;
  LimitCheck check;
  check.rLo = problem.lowerRadius();
  check.rHi = problem.upperRadius();
  check.limits = problem.limits;
  const bool radiusFree = problem.radiusMode == RadiusMode::Adaptive;
  // A held radius is exactly constant (as in the optimizer).
  const double r0 = radiusFree ? start.r : check.rLo;
  const double rDot0 = radiusFree ? start.rDot : 0.0;
  double T1 = 0.0, T2 = 0.0, tolerance = 0.0;
  if (!findDurations(start, r0, rDot0, check, options, 0.0, T1, T2)) {
    tolerance = options.verification.dynamicTolerance;
    if (!findDurations(start, r0, rDot0, check, options, tolerance, T1, T2)) {
      std::ostringstream msg;
      msg << "no braking profile within the limits in " << options.maxDurationS << " s";
      result.reason = msg.str();
      return result;
    }
  }
  result.trajectory = chooseRadius(problem, start, r0, rDot0, T1, T2, check, tolerance);
  const Eigen::Vector4d rest = result.trajectory.evaluate(result.trajectory.duration());
  result.restPosition = rest.head<3>();
  result.restRadius = rest(3);

  // The verifier's endpoint check compares with the problem's start and goal: here the stop.
  PlanningProblem stop = problem;
  applyStartState(stop, start);
  stop.startRadius = r0;
  stop.goalPosition = result.restPosition;
  stop.goalRadius = result.restRadius;
  const VerificationResult v = verifyTrajectory(stop, result.trajectory, options.verification);
  result.verified = v.passed;
  if (!v.passed) result.reason = "braking trajectory refused: " + v.message;
  return result;
}

}  // namespace morphplan
