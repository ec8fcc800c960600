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
using Coeffs6 = Eigen::Matrix<double, 6, 1>;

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

// One position column of the two-piece brake: piece 1 starts at start[0..3] (value and its
// first three derivatives), the joint at T1 is C^4 (snap continuity as well), and piece 2 ends
// at T2 at rest with a free value (d1 = d2 = d3 = 0). Twelve conditions for the twelve
// coefficients; nullopt when the system is singular.
std::optional<Coeffs12> solvePosition(const double start[4], double T1, double T2) {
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
  for (int k = 1; k < 4; ++k, ++row) A.block<1, 6>(row, 6) = basis(T2, k);
  const Eigen::FullPivLU<Eigen::Matrix<double, 12, 12>> lu(A);
  if (!lu.isInvertible()) return std::nullopt;
  const Coeffs12 c = lu.solve(b);
  if (!((A * c - b).norm() <= 1e-9 * (1.0 + b.norm()))) return std::nullopt;
  return c;
}

// The radius brake: one quintic over [0, Tr] from (r0, r'0, r'' = 0) to rest (r' = r'' = 0) at
// `radiusEnd`, or (nullopt) wherever a zero third derivative at rest puts it; the radius then
// holds. It has its own, shorter time scale than the position brake (its rate brakes quickly).
Coeffs6 solveRadius(double r0, double rDot0, double Tr, std::optional<double> radiusEnd) {
  Eigen::Matrix<double, 6, 6> A;
  Coeffs6 b = Coeffs6::Zero();
  A.row(0) = basis(0.0, 0);
  A.row(1) = basis(0.0, 1);
  A.row(2) = basis(0.0, 2);
  b(0) = r0;
  b(1) = rDot0;
  A.row(3) = radiusEnd ? basis(Tr, 0) : basis(Tr, 3);
  b(3) = radiusEnd ? *radiusEnd : 0.0;
  A.row(4) = basis(Tr, 1);
  A.row(5) = basis(Tr, 2);
  return A.fullPivLu().solve(b);
}

// Coefficients of c(s + shift) in s (Taylor shift of a quintic).
Coeffs6 shifted(const Coeffs6& c, double shift) {
  Coeffs6 out = Coeffs6::Zero();
  for (int k = 0; k < 6; ++k)
    for (int m = k; m < 6; ++m) {
      double binom = 1.0;
      for (int i = 0; i < k; ++i) binom = binom * (m - i) / (i + 1);
      out(k) += binom * std::pow(shift, m - k) * c(m);
    }
  return out;
}

// A column as pieces starting at `starts` (the last ends at `end`), at rest after `end`.
struct Column {
  std::vector<double> starts;
  std::vector<Coeffs6> coeffs;
  double end = 0.0;
  // Coefficients over the interval starting at t (t one of the merged breakpoints).
  Coeffs6 at(double t) const {
    if (t >= end - 1e-12) {
      Coeffs6 rest = Coeffs6::Zero();
      rest(0) = basis(end - starts.back(), 0) * coeffs.back();
      return rest;
    }
    std::size_t k = 0;
    while (k + 1 < starts.size() && starts[k + 1] <= t + 1e-12) ++k;
    return shifted(coeffs[k], t - starts[k]);
  }
};

// How the radius comes to rest: braked over Tr1 to rest wherever its rate takes it, then
// (shrinkS > 0) shrunk rest-to-rest over shrinkS to shrinkTo.
struct RadiusPlan {
  double r0 = 0.0, rDot0 = 0.0, Tr1 = 0.1;
  double shrinkTo = 0.0, shrinkS = 0.0;
};

Column radiusColumn(const RadiusPlan& rp) {
  Column c{{0.0}, {solveRadius(rp.r0, rp.rDot0, rp.Tr1, std::nullopt)}, rp.Tr1};
  if (rp.shrinkS > 0.0) {
    const double held = basis(rp.Tr1, 0) * c.coeffs[0];
    c.starts.push_back(rp.Tr1);
    c.coeffs.push_back(solveRadius(held, 0.0, rp.shrinkS, rp.shrinkTo));
    c.end = rp.Tr1 + rp.shrinkS;
  }
  return c;
}

// The brake from `s`: positions braking over T1 + T2 to rest wherever they stop, the radius as
// `rp` says; pieces at the union of the breakpoints, each column at rest after its end. Empty
// when singular.
PiecewiseTrajectory brake(const StitchState& s, double T1, double T2, const RadiusPlan& rp) {
  Column columns[4];
  for (int col = 0; col < 3; ++col) {
    const double start[4] = {s.p(col), s.v(col), s.a(col), s.j(col)};
    const std::optional<Coeffs12> c = solvePosition(start, T1, T2);
    if (!c) return {};
    columns[col] = Column{{0.0, T1}, {c->head<6>(), c->tail<6>()}, T1 + T2};
  }
  columns[3] = radiusColumn(rp);
  std::vector<double> breaks{0.0, T1, T1 + T2, columns[3].end};
  breaks.insert(breaks.end(), columns[3].starts.begin(), columns[3].starts.end());
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return b - a < 1e-9; }),
               breaks.end());
  std::vector<TrajectoryPiece> pieces;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    TrajectoryPiece piece;
    piece.duration = breaks[k + 1] - breaks[k];
    for (int col = 0; col < 4; ++col) piece.coefficients.col(col) = columns[col].at(breaks[k]);
    pieces.push_back(piece);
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

// The shortest time on the grid (and split between the two position pieces) whose position
// brake is within the limits at `tolerance` (the radius held still meanwhile); sets T1, T2.
bool findDurations(const StitchState& s, const LimitCheck& c, const SafeStopOptions& o, double tolerance,
                   double& T1, double& T2) {
  RadiusPlan still;
  still.r0 = 0.5 * (c.rLo + c.rHi);
  for (double T = o.minDurationS; T <= o.maxDurationS * (1.0 + 1e-12); T *= o.durationGrowth)
    for (const double f : {0.5, 0.3, 0.7, 0.15}) {
      if (withinLimits(brake(s, f * T, (1.0 - f) * T, still), c, tolerance)) {
        T1 = f * T;
        T2 = (1.0 - f) * T;
        return true;
      }
    }
  return false;
}

// The shortest time on the grid for which the radius plan with that time in `field` is within
// the limits (the positions at rest).
std::optional<double> radiusDuration(RadiusPlan rp, double RadiusPlan::*field, const LimitCheck& c,
                                     const SafeStopOptions& o, double tolerance) {
  const StitchState still;
  for (double T = o.minDurationS; T <= o.maxDurationS * (1.0 + 1e-12); T *= o.durationGrowth) {
    rp.*field = T;
    if (withinLimits(brake(still, 0.05, 0.05, rp), c, tolerance)) return T;
  }
  return std::nullopt;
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

// The brake with the radius braked to rest wherever its rate takes it, or (adaptive mode) then
// shrunk to r_min, whichever keeps the larger sampled clearance (the shrink on a tie). Empty when
// the radius rate cannot be braked within the limits.
PiecewiseTrajectory chooseRadius(const PlanningProblem& problem, const StitchState& s, double r0,
                                 double rDot0, double T1, double T2, const LimitCheck& c,
                                 const SafeStopOptions& o, double tolerance) {
  RadiusPlan rp;
  rp.r0 = r0;
  rp.rDot0 = rDot0;
  const std::optional<double> Tr1 = radiusDuration(rp, &RadiusPlan::Tr1, c, o, tolerance);
  if (!Tr1) return {};
  rp.Tr1 = *Tr1;
  PiecewiseTrajectory best;
  double bestClearance = -std::numeric_limits<double>::infinity();
  auto consider = [&](const PiecewiseTrajectory& t) {
    if (!withinLimits(t, c, tolerance)) return;
    const double clr = sampledClearance(problem, t);
    if (clr > bestClearance) {
      best = t;
      bestClearance = clr;
    }
  };
  const double held = basis(rp.Tr1, 0) * radiusColumn(rp).coeffs[0];
  if (problem.radiusMode == RadiusMode::Adaptive && held > c.rLo + 1e-6) {
    RadiusPlan shrink = rp;
    shrink.shrinkTo = c.rLo;
    if (const std::optional<double> Ts = radiusDuration(shrink, &RadiusPlan::shrinkS, c, o, tolerance)) {
      shrink.shrinkS = *Ts;
      consider(brake(s, T1, T2, shrink));
    }
  }
  consider(brake(s, T1, T2, rp));
  return best;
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
  if (!findDurations(start, check, options, 0.0, T1, T2)) {
    tolerance = options.verification.dynamicTolerance;
    if (!findDurations(start, check, options, tolerance, T1, T2)) {
      std::ostringstream msg;
      msg << "no braking profile within the limits in " << options.maxDurationS << " s";
      result.reason = msg.str();
      return result;
    }
  }
  result.trajectory = chooseRadius(problem, start, r0, rDot0, T1, T2, check, options, tolerance);
  if (result.trajectory.empty() && tolerance == 0.0) {
    tolerance = options.verification.dynamicTolerance;
    result.trajectory = chooseRadius(problem, start, r0, rDot0, T1, T2, check, options, tolerance);
  }
  if (result.trajectory.empty()) {
    result.reason = "no radius brake within the radius limits (its rate is too high this close to a bound)";
    return result;
  }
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
