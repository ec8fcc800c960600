#include "plugins/frontends/kinodynamic_heuristic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace morphplan {

namespace {

// Largest real root of y^3 + a y^2 + b y + c = 0.
double largestCubicRoot(double a, double b, double c) {
  const double P = b - a * a / 3.0;
  const double Q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
  const double disc = 0.25 * Q * Q + P * P * P / 27.0;
  double t;
  if (disc > 0.0) {
    const double sq = std::sqrt(disc);
    t = std::cbrt(-0.5 * Q + sq) + std::cbrt(-0.5 * Q - sq);
  } else if (P < 0.0) {
    const double arg = std::clamp((1.5 * Q / P) * std::sqrt(-3.0 / P), -1.0, 1.0);
    t = 2.0 * std::sqrt(-P / 3.0) * std::cos(std::acos(arg) / 3.0);
  } else {
    t = 0.0;
  }
  double y = t - a / 3.0;
  for (int i = 0; i < 3; ++i) {  // Newton polish against cancellation in the formulas
    const double f = ((y + a) * y + b) * y + c;
    const double df = (3.0 * y + 2.0 * a) * y + b;
    if (std::abs(df) < 1e-300) break;
    y -= f / df;
  }
  return y;
}

int solveQuadratic(double b, double c, double* out) {  // x^2 + b x + c = 0
  const double disc = b * b - 4.0 * c;
  if (disc < 0.0) return 0;
  const double sq = std::sqrt(disc);
  // Numerically stable pair.
  const double q = -0.5 * (b + (b >= 0.0 ? sq : -sq));
  int n = 0;
  if (q != 0.0) {
    out[n++] = q;
    out[n++] = c / q;
  } else {
    out[n++] = 0.0;
    out[n++] = 0.0;
  }
  return n;
}

}  // namespace

double radiusRegularisationIntegral(double r0, double vr0, double ar, double dt, double rMax) {
  static const double kNode = 0.5 * std::sqrt(3.0 / 5.0);
  const double nodes[3] = {0.5 - kNode, 0.5, 0.5 + kNode};
  const double weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double t = nodes[i] * dt;
    const double e = (r0 + vr0 * t + 0.5 * ar * t * t - rMax) / rMax;
    sum += weights[i] * e * e;
  }
  return sum * dt;
}

double primitiveCost(const Eigen::Vector4d& u, double r0, double vr0, double dt, double rMax,
                     double radiusWeight, double wTime) {
  return u.squaredNorm() * dt + radiusWeight * radiusRegularisationIntegral(r0, vr0, u[3], dt, rMax) +
         wTime * dt;
}

double obvpAxisEffort(double p0, double v0, double p1, double v1, double T) {
  const double d = p1 - p0;
  return 12.0 * d * d / (T * T * T) - 12.0 * d * (v0 + v1) / (T * T) +
         4.0 * (v0 * v0 + v0 * v1 + v1 * v1) / T;
}

void obvpCoefficients(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& p1,
                      const Eigen::Vector4d& v1, double T, Eigen::Vector4d& c2, Eigen::Vector4d& c3) {
  // x(T) = p0 + v0 T + c2 T^2 + c3 T^3 = p1 and v(T) = v0 + 2 c2 T + 3 c3 T^2 = v1.
  const Eigen::Vector4d D = p1 - p0 - v0 * T;
  const Eigen::Vector4d E = v1 - v0;
  c3 = (E * T - 2.0 * D) / (T * T * T);
  c2 = (3.0 * D - E * T) / (T * T);
}

int solveDepressedQuartic(double p, double q, double r, double roots[4]) {
  int n = 0;
  const double scale = 1.0 + std::abs(p) + std::abs(r);
  if (std::abs(q) < 1e-12 * scale) {
    double y[2];
    const int ny = solveQuadratic(p, r, y);
    for (int i = 0; i < ny; ++i) {
      if (y[i] < 0.0) continue;
      const double s = std::sqrt(y[i]);
      roots[n++] = s;
      roots[n++] = -s;
    }
  } else {
    const double m = largestCubicRoot(p, 0.25 * p * p - r, -0.125 * q * q);
    if (!(m > 0.0)) return 0;
    const double s = std::sqrt(2.0 * m);
    double x[2];
    int nx = solveQuadratic(-s, m + 0.5 * p + 0.5 * q / s, x);
    for (int i = 0; i < nx; ++i) roots[n++] = x[i];
    nx = solveQuadratic(s, m + 0.5 * p - 0.5 * q / s, x);
    for (int i = 0; i < nx; ++i) roots[n++] = x[i];
  }
  for (int i = 0; i < n; ++i) {
    double xr = roots[i];
    for (int k = 0; k < 2; ++k) {
      const double f = ((xr * xr + p) * xr + q) * xr + r;
      const double df = (4.0 * xr * xr + 2.0 * p) * xr + q;
      if (std::abs(df) < 1e-300) break;
      xr -= f / df;
    }
    roots[i] = xr;
  }
  return n;
}

double minimumDuration(const Eigen::Vector4d& p0, const Eigen::Vector4d& p1, double maxVel,
                       double maxRadiusRate) {
  return std::max((p1 - p0).head<3>().norm() / maxVel, std::abs(p1[3] - p0[3]) / maxRadiusRate);
}

ObvpSolution solveObvp(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& p1,
                       double wTime, double minDuration) {
  const Eigen::Vector4d d = p1 - p0;
  const double A = 12.0 * d.squaredNorm();
  const double B = -12.0 * d.dot(v0);
  const double C = 4.0 * v0.squaredNorm();
  ObvpSolution best;
  if (A < 1e-18 && C < 1e-18) return best;  // already at the goal at rest
  auto J = [&](double T) { return A / (T * T * T) + B / (T * T) + C / T + wTime * T; };
  double roots[4];
  const int n = solveDepressedQuartic(-C / wTime, -2.0 * B / wTime, -3.0 * A / wTime, roots);
  best.cost = std::numeric_limits<double>::infinity();
  if (minDuration > 1e-9) {
    best.duration = minDuration;
    best.cost = J(minDuration);
  }
  for (int i = 0; i < n; ++i) {
    const double T = roots[i];
    if (!(T > 1e-9) || T < minDuration) continue;
    const double c = J(T);
    if (c < best.cost) {
      best.cost = c;
      best.duration = T;
    }
  }
  if (!std::isfinite(best.cost)) {
    // Not reached for A > 0 (the quartic has a positive root); a safe fallback otherwise.
    best.duration = std::max(1e-3, std::sqrt(std::max(C, 1e-12) / wTime));
    best.cost = J(best.duration);
  }
  return best;
}

bool shotWithinLimits(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& goal,
                      double T, const DynamicLimits& limits, double rLo, double rHi) {
  return shotWithinLimits(p0, v0, goal, Eigen::Vector4d::Zero(), T, limits, rLo, rHi);
}

bool shotWithinLimits(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& p1,
                      const Eigen::Vector4d& v1, double T, const DynamicLimits& limits, double rLo,
                      double rHi) {
  Eigen::Vector4d c2, c3;
  obvpCoefficients(p0, v0, p1, v1, T, c2, c3);
  // ||a|| of x, y, z is convex in t (a is linear), so its ends bound it; ||v|| and r are sampled
  // finely (their extrema are interior in general).
  const int n = 64;
  const double tolV = limits.maxVel * (1.0 + 1e-9), tolA = limits.maxAcc * (1.0 + 1e-9);
  for (int i = 0; i <= n; ++i) {
    const double t = T * i / n;
    const Eigen::Vector4d v = v0 + 2.0 * c2 * t + 3.0 * c3 * t * t;
    const Eigen::Vector4d a = 2.0 * c2 + 6.0 * c3 * t;
    const double r = p0[3] + v0[3] * t + c2[3] * t * t + c3[3] * t * t * t;
    if (v.head<3>().norm() > tolV || a.head<3>().norm() > tolA) return false;
    if (std::abs(v[3]) > limits.maxRadiusRate * (1.0 + 1e-9) ||
        std::abs(a[3]) > limits.maxRadiusAcc * (1.0 + 1e-9))
      return false;
    if (r < rLo - 1e-9 || r > rHi + 1e-9) return false;
  }
  return true;
}

}  // namespace morphplan
