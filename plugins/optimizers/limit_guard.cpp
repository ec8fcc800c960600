#include "plugins/optimizers/limit_guard.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plugins/optimizers/polynomial_extrema.h"

namespace morphplan {
namespace {

// Column `col` of a piece's coefficients, differentiated `order` times.
Polynomial column(const TrajectoryPiece& piece, int col, int order) {
  Polynomial p = piece.coefficients.col(col);
  for (int k = 0; k < order; ++k) p = derivative(p);
  return p;
}

// |d^order p / dt^order|^2 over the three position columns.
Polynomial squaredNorm(const TrajectoryPiece& piece, int order) {
  Polynomial sum = Polynomial::Zero(1);
  for (int c = 0; c < 3; ++c) {
    const Polynomial d = column(piece, c, order);
    const Polynomial sq = multiply(d, d);
    if (sq.size() > sum.size()) sum.conservativeResizeLike(Polynomial::Zero(sq.size()));
    sum.head(sq.size()) += sq;
  }
  return sum;
}

double maxAbs(const Polynomial& p, double T) {
  const PolynomialRange r = polynomialRange(p, 0.0, T);
  return std::max(std::abs(r.min), std::abs(r.max));
}

bool moving(const PiecewiseTrajectory& trajectory, double t) {
  return trajectory.evaluate(t, 1).norm() > 1e-9 || trajectory.evaluate(t, 2).norm() > 1e-9;
}

// A held start (LimitGuardSettings::holdStart) that a dilation would change: any of v, a, j, r'
// non-zero (dilation scales them; exact zeros stay zero).
bool heldStartMoving(const PiecewiseTrajectory& trajectory) {
  for (int order = 1; order <= 3; ++order)
    if (!trajectory.evaluate(0.0, order).isZero(0.0)) return true;
  return false;
}

}  // namespace

TrajectoryExtrema trajectoryExtrema(const PiecewiseTrajectory& trajectory) {
  TrajectoryExtrema e;
  if (trajectory.empty()) return e;
  e.minRadius = e.maxRadius = trajectory.evaluate(0.0)(3);
  double start = 0.0;
  for (const TrajectoryPiece& piece : trajectory.pieces()) {
    const double T = piece.duration;
    const PolynomialRange r = polynomialRange(column(piece, 3, 0), 0.0, T);
    if (r.min < e.minRadius) {
      e.minRadius = r.min;
      e.tMinRadius = start + r.argMin;
    }
    if (r.max > e.maxRadius) {
      e.maxRadius = r.max;
      e.tMaxRadius = start + r.argMax;
    }
    e.maxSpeed =
        std::max(e.maxSpeed, std::sqrt(std::max(0.0, polynomialRange(squaredNorm(piece, 1), 0.0, T).max)));
    e.maxAcc =
        std::max(e.maxAcc, std::sqrt(std::max(0.0, polynomialRange(squaredNorm(piece, 2), 0.0, T).max)));
    e.maxRadiusRate = std::max(e.maxRadiusRate, maxAbs(column(piece, 3, 1), T));
    e.maxRadiusAcc = std::max(e.maxRadiusAcc, maxAbs(column(piece, 3, 2), T));
    start += T;
  }
  return e;
}

PiecewiseTrajectory dilateTime(const PiecewiseTrajectory& trajectory, double s) {
  std::vector<TrajectoryPiece> pieces = trajectory.pieces();
  for (TrajectoryPiece& piece : pieces) {
    piece.duration *= s;
    double f = 1.0;
    for (int k = 0; k < 6; ++k, f /= s) piece.coefficients.row(k) *= f;
  }
  return PiecewiseTrajectory(std::move(pieces));
}

namespace {

// The affine map's target range for extrema e (a violated side lands 1 nm inside its bound).
void mapTarget(const TrajectoryExtrema& e, const LimitGuardSettings& s, double& lo, double& hi,
               double& scale) {
  // A side within 1 nm of (or beyond) its bound lands 1 nm inside it, so rounding in the map
  // cannot leave an end a few ulp outside.
  lo = std::max(e.minRadius, s.rMin + 1e-9);
  hi = std::min(e.maxRadius, s.rMax - 1e-9);
  const double span = e.maxRadius - e.minRadius;
  scale = span > 0.0 ? std::max(0.0, hi - lo) / span : 0.0;
}

// The affine radius map [min, max] -> [max(min, rMin), min(max, rMax)]: the side that is inside
// stays where it is, so an overshoot above r_max only shrinks the body (never a new contact).
// Returns the slope, or 1 when nothing is outside or the map would move a boundary radius too far.
double mapRadius(PiecewiseTrajectory& trajectory, const TrajectoryExtrema& e, const LimitGuardSettings& s,
                 std::string& note) {
  if (e.minRadius >= s.rMin && e.maxRadius <= s.rMax) return 1.0;
  double lo = 0.0, hi = 0.0, scale = 1.0;
  mapTarget(e, s, lo, hi, scale);
  auto mapped = [&](double r) { return lo + scale * (r - e.minRadius); };
  const double T = trajectory.duration();
  const double r0 = trajectory.evaluate(0.0)(3), r1 = trajectory.evaluate(T)(3);
  const double shift = std::max(std::abs(mapped(r0) - r0), std::abs(mapped(r1) - r1));
  if (shift > s.maxBoundaryRadiusShift) {
    std::ostringstream msg;
    msg << "radius range [" << e.minRadius << ", " << e.maxRadius
        << "] m not mapped: the boundary radius would move " << shift << " m";
    note = msg.str();
    return 1.0;
  }
  std::vector<TrajectoryPiece> pieces = trajectory.pieces();
  for (TrajectoryPiece& piece : pieces) {
    piece.coefficients.col(3) *= scale;
    piece.coefficients(0, 3) += lo - scale * e.minRadius;
  }
  trajectory = PiecewiseTrajectory(std::move(pieces));
  return scale;
}

// The smallest s >= 1 with every dynamic extremum inside its limit after dilation by s.
double dilationNeeded(const TrajectoryExtrema& e, const LimitGuardSettings& s) {
  const double k = 1.0 + s.dynamicTolerance;
  double f = 1.0;
  f = std::max(f, e.maxSpeed / (k * s.limits.maxVel));
  f = std::max(f, std::sqrt(e.maxAcc / (k * s.limits.maxAcc)));
  if (s.radiusFree) {
    f = std::max(f, e.maxRadiusRate / (k * s.limits.maxRadiusRate));
    f = std::max(f, std::sqrt(e.maxRadiusAcc / (k * s.limits.maxRadiusAcc)));
  }
  return f;
}

bool inside(const TrajectoryExtrema& e, const LimitGuardSettings& s) {
  const bool radius = !s.radiusFree || (e.minRadius >= s.rMin && e.maxRadius <= s.rMax);
  return radius && dilationNeeded(e, s) <= 1.0;
}

}  // namespace

double radiusMapReach(const PiecewiseTrajectory& trajectory, const LimitGuardSettings& settings) {
  if (trajectory.empty() || !settings.radiusFree) return 0.0;
  const TrajectoryExtrema e = trajectoryExtrema(trajectory);
  if (e.minRadius >= settings.rMin && e.maxRadius <= settings.rMax) return 0.0;
  double lo = 0.0, hi = 0.0, scale = 1.0;
  mapTarget(e, settings, lo, hi, scale);
  auto mapped = [&](double r) { return lo + scale * (r - e.minRadius); };
  const double r0 = trajectory.evaluate(0.0)(3), r1 = trajectory.evaluate(trajectory.duration())(3);
  return std::max({settings.rMin - e.minRadius, e.maxRadius - settings.rMax, std::abs(mapped(r0) - r0),
                   std::abs(mapped(r1) - r1)});
}

LimitGuardReport enforceLimits(PiecewiseTrajectory& trajectory, const LimitGuardSettings& settings) {
  LimitGuardReport report;
  if (trajectory.empty()) return report;
  report.before = trajectoryExtrema(trajectory);
  TrajectoryExtrema e = report.before;
  if (settings.radiusFree && settings.holdStart &&
      (e.minRadius < settings.rMin || e.maxRadius > settings.rMax)) {
    report.note = "radius range not mapped: the start state is held";
  } else if (settings.radiusFree) {
    report.radiusScale = mapRadius(trajectory, e, settings, report.note);
    if (report.radiusScale != 1.0) e = trajectoryExtrema(trajectory);
  }
  const double need = dilationNeeded(e, settings);
  if (need > 1.0) {
    if (moving(trajectory, 0.0) || moving(trajectory, trajectory.duration()) ||
        (settings.holdStart && heldStartMoving(trajectory))) {
      report.note += std::string(report.note.empty() ? "" : "; ") +
                     "time not dilated: the trajectory starts or ends moving";
    } else {
      // A hair above the exact factor, so rounding cannot leave a limit a hair outside.
      report.timeDilation = need * (1.0 + 1e-9);
      trajectory = dilateTime(trajectory, report.timeDilation);
      e = trajectoryExtrema(trajectory);
    }
  }
  report.after = e;
  report.withinLimits = inside(e, settings);
  return report;
}

}  // namespace morphplan
