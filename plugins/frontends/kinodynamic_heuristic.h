#pragma once
// Closed-form pieces of the kinodynamic search over X = [p, r, v, v_r] (four double-integrator
// axes x, y, z, r): the primitive edge cost g_c of the paper, and the optimal two-point boundary
// value problem (OBVP) used both as the heuristic and as the analytic "shot" to the goal.
#include <Eigen/Core>

#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Integral over [0, dt] of ((r(t) - rMax) / rMax)^2 for r(t) = r0 + vr0 t + ar t^2 / 2 (exact:
 *  3-point Gauss-Legendre, the integrand is a quartic). */
double radiusRegularisationIntegral(double r0, double vr0, double ar, double dt, double rMax);

/** Edge cost of one primitive, g_c = ||u||^2 dT + a * integral(((r - r_max)/r_max)^2) + w_T dT.
 *  The radius term integrates r(t) along the primitive; for a primitive at constant radius it
 *  equals the paper's a ((r - r_max)/r_max)^2 dT. @param u the 4-D control (x, y, z, r). */
double primitiveCost(const Eigen::Vector4d& u, double r0, double vr0, double dt, double rMax,
                     double radiusWeight, double wTime);

/** Minimum control effort integral(u^2) of one double-integrator axis from (p0, v0) to (p1, v1)
 *  in time T (the cubic-in-time optimum). */
double obvpAxisEffort(double p0, double v0, double p1, double v1, double T);

/** Cubic x(t) = p0 + v0 t + c2 t^2 + c3 t^3 joining (p0, v0) to (p1, v1) in time T, per axis. */
void obvpCoefficients(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& p1,
                      const Eigen::Vector4d& v1, double T, Eigen::Vector4d& c2, Eigen::Vector4d& c3);

/** Optimum of the OBVP to a rest state: cost = min_T sum_axes effort + wTime T, at T = duration. */
struct ObvpSolution {
  double cost = 0.0;
  double duration = 0.0;
};

/** Solves min_{T >= minDuration} J(T) = A/T^3 + B/T^2 + C/T + wTime T to the goal p1 at rest
 *  (v1 = 0) over the four axes. Its stationarity condition is the depressed quartic
 *  wTime T^4 - C T^2 - 2 B T - 3 A = 0, solved in closed form (Ferrari) and polished by Newton
 *  steps; the bound is a candidate too. wTime must be > 0. A duration bound that every feasible
 *  motion obeys (e.g. distance / v_max) keeps the result a lower bound of the true cost. */
ObvpSolution solveObvp(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& p1,
                       double wTime, double minDuration = 0.0);

/** Shortest duration any motion from p0 to p1 can take within the speed bounds:
 *  max(|dp_xyz| / maxVel, |dr| / maxRadiusRate). */
double minimumDuration(const Eigen::Vector4d& p0, const Eigen::Vector4d& p1, double maxVel,
                       double maxRadiusRate);

/** Real roots of x^4 + p x^2 + q x + r = 0; returns how many were written to roots. */
int solveDepressedQuartic(double p, double q, double r, double roots[4]);

/** True when the cubic OBVP curve from (p0, v0) to goal (at rest) of duration T keeps
 *  ||v|| <= v_max, ||a|| <= a_max (x, y, z), |v_r| <= omega_max, |a_r| <= alpha_max and r in [rLo, rHi].
 *  (The commonly used open implementation skips this check.) */
bool shotWithinLimits(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& goal,
                      double T, const DynamicLimits& limits, double rLo, double rHi);
/** The same check for the cubic ending at (p1, v1) (a passage entry with its velocity). */
bool shotWithinLimits(const Eigen::Vector4d& p0, const Eigen::Vector4d& v0, const Eigen::Vector4d& p1,
                      const Eigen::Vector4d& v1, double T, const DynamicLimits& limits, double rLo,
                      double rHi);

}  // namespace morphplan
