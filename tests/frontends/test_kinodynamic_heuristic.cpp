// The A*'s closed-form pieces against hand-computed values and brute force.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "plugins/frontends/kinodynamic_astar.h"
#include "plugins/frontends/kinodynamic_heuristic.h"

namespace morphplan {
namespace {

using Vec4 = Eigen::Vector4d;

TEST(PrimitiveCost, MatchesThePaperAtConstantRadius) {
  // g_c = ||u||^2 dT + a ((r - r_max)/r_max)^2 dT + w_T dT with u = (1, 2, 0, 0), r = r_max / 2.
  const double rMax = 0.2, a = 20.0, wT = 10.0, dT = 0.6;
  const Vec4 u(1.0, 2.0, 0.0, 0.0);
  const double expected = 5.0 * 0.6 + 20.0 * 0.25 * 0.6 + 10.0 * 0.6;  // 3 + 3 + 6
  EXPECT_NEAR(primitiveCost(u, 0.1, 0.0, dT, rMax, a, wT), expected, 1e-12);
  EXPECT_NEAR(primitiveCost(u, rMax, 0.0, dT, rMax, a, wT), 3.0 + 6.0, 1e-12);
}

TEST(PrimitiveCost, IntegratesAVaryingRadiusExactly) {
  // r(t) = r0 + vr t + ar t^2 / 2: compare with a fine midpoint sum.
  const double r0 = 0.20, vr = -0.2, ar = 0.5, dT = 0.6, rMax = 0.211;
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * dT / n;
    const double e = (r0 + vr * t + 0.5 * ar * t * t - rMax) / rMax;
    sum += e * e * dT / n;
  }
  EXPECT_NEAR(radiusRegularisationIntegral(r0, vr, ar, dT, rMax), sum, 1e-10);
  // Hand value for a linear ramp r = r_max - c t: integral of (c t / r_max)^2 = c^2 dT^3 / (3 r_max^2).
  EXPECT_NEAR(radiusRegularisationIntegral(0.2, -0.1, 0.0, 0.6, 0.2), 0.01 * 0.216 / (3 * 0.04), 1e-12);
  const Vec4 u(0.0, 0.0, 0.0, ar);
  EXPECT_NEAR(primitiveCost(u, r0, vr, dT, rMax, 2.0, 1.0), ar * ar * dT + 2.0 * sum + dT, 1e-9);
}

TEST(Obvp, AxisEffortMatchesTheLinearAccelerationOptimum) {
  // Optimal a(t) = alpha t + beta; solve its two boundary conditions and integrate a^2.
  const double p0 = 0.3, v0 = -1.2, p1 = 2.0, v1 = 0.5, T = 1.7;
  Eigen::Matrix2d M;
  M << T * T * T / 6.0, T * T / 2.0, T * T / 2.0, T;
  const Eigen::Vector2d ab = M.inverse() * Eigen::Vector2d(p1 - p0 - v0 * T, v1 - v0);
  const double alpha = ab[0], beta = ab[1];
  const double effort = alpha * alpha * T * T * T / 3.0 + alpha * beta * T * T + beta * beta * T;
  EXPECT_NEAR(obvpAxisEffort(p0, v0, p1, v1, T), effort, 1e-10);
}

TEST(Obvp, CoefficientsMeetTheBoundaryConditions) {
  const Vec4 p0(0, 1, 2, 0.2), v0(1, -1, 0.5, 0.01), p1(3, -1, 1, 0.15), v1(0, 0, 0, 0);
  const double T = 2.3;
  Vec4 c2, c3;
  obvpCoefficients(p0, v0, p1, v1, T, c2, c3);
  EXPECT_TRUE((p0 + v0 * T + c2 * T * T + c3 * T * T * T).isApprox(p1, 1e-12));
  EXPECT_LT((v0 + 2 * c2 * T + 3 * c3 * T * T).norm(), 1e-12);
}

TEST(Obvp, RestToRestOptimumByHand) {
  // One axis, d = 1, w = 10: J = 12/T^3 + 10 T, T* = (36/10)^(1/4), J* = 12/T*^3 + 10 T*.
  const double Tstar = std::pow(3.6, 0.25);
  const ObvpSolution s = solveObvp(Vec4(0, 0, 0, 0), Vec4::Zero(), Vec4(1, 0, 0, 0), 10.0);
  EXPECT_NEAR(s.duration, Tstar, 1e-9);
  EXPECT_NEAR(s.cost, 12.0 / std::pow(Tstar, 3) + 10.0 * Tstar, 1e-9);
  EXPECT_NEAR(s.cost, 18.3657, 1e-3);
}

TEST(Obvp, ClosedFormMinimumMatchesBruteForce) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> pos(-10, 10), vel(-2, 2), rad(0.131, 0.211), rv(-0.3, 0.3);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec4 p0(pos(gen), pos(gen), pos(gen) * 0.2, rad(gen)), v0(vel(gen), vel(gen), vel(gen), rv(gen));
    const Vec4 p1(pos(gen), pos(gen), pos(gen) * 0.2, rad(gen));
    const double w = trial % 2 ? 10.0 : 1.0;
    const ObvpSolution s = solveObvp(p0, v0, p1, w);
    double best = 1e300;
    for (double T = 1e-3; T < 60.0; T *= 1.0005) {
      double J = w * T;
      for (int k = 0; k < 4; ++k) J += obvpAxisEffort(p0[k], v0[k], p1[k], 0.0, T);
      best = std::min(best, J);
    }
    EXPECT_NEAR(s.cost, best, 1e-3 * (1 + best)) << "trial " << trial;
    EXPECT_LE(s.cost, best + 1e-9 * (1 + best));
  }
}

TEST(Obvp, DurationBoundIsRespectedAndStaysALowerBound) {
  // 40 m to a goal at rest with v_max = 2: T >= 20 s. Unbounded, J* = 18.4 sqrt(40) at T = 8.7 s.
  const Vec4 p0 = Vec4::Zero(), goal(40, 0, 0, 0);
  const double Tmin = minimumDuration(p0, goal, 2.0, 0.3);
  EXPECT_DOUBLE_EQ(Tmin, 20.0);
  const ObvpSolution free = solveObvp(p0, Vec4::Zero(), goal, 10.0);
  const ObvpSolution bounded = solveObvp(p0, Vec4::Zero(), goal, 10.0, Tmin);
  EXPECT_LT(free.duration, Tmin);
  EXPECT_DOUBLE_EQ(bounded.duration, Tmin);
  EXPECT_NEAR(bounded.cost, 12.0 * 1600.0 / 8000.0 + 10.0 * 20.0, 1e-9);
  // A feasible plan (trapezoid at a = 2, v = 2: 21 s, effort 2 * 4 * 1 s) costs more.
  EXPECT_LE(bounded.cost, 2.0 * 4.0 + 10.0 * 21.0);
  // The radius rate bounds the duration too.
  EXPECT_DOUBLE_EQ(minimumDuration(Vec4(0, 0, 0, 0.211), Vec4(0.1, 0, 0, 0.131), 2.0, 0.3), 0.08 / 0.3);
}

TEST(Obvp, DepressedQuarticRootsAreRoots) {
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> c(-50, 50);
  for (int trial = 0; trial < 500; ++trial) {
    const double p = c(gen), q = c(gen), r = c(gen);
    double roots[4];
    const int n = solveDepressedQuartic(p, q, r, roots);
    for (int i = 0; i < n; ++i) {
      const double x = roots[i];
      EXPECT_NEAR(((x * x + p) * x + q) * x + r, 0.0,
                  1e-7 * (1 + std::abs(x * x * x * x) + std::abs(p * x * x)));
    }
    // r < 0 always has a positive and a negative root.
    if (r < 0) {
      bool pos = false, neg = false;
      for (int i = 0; i < n; ++i) (roots[i] > 0 ? pos : neg) = true;
      EXPECT_TRUE(pos && neg) << p << " " << q << " " << r;
    }
  }
}

TEST(Obvp, HeuristicIsALowerBoundOfAnyPrimitiveSequenceToRest) {
  // Admissibility (lambda = 1, radius term excluded): accelerate for 1 s then brake to rest in 1 s;
  // the effort + time of that feasible plan is at least the OBVP optimum to its end state.
  const Vec4 p0 = Vec4::Zero(), v0 = Vec4::Zero(), u(1.0, 0.5, 0.0, 0.1);
  const Vec4 p1 = p0 + 0.5 * u, v1 = u;
  const Vec4 p2 = p1 + v1 - 0.5 * u;
  const double w = 10.0;
  const double planCost = 2.0 * u.squaredNorm() + w * 2.0;
  EXPECT_LE(solveObvp(p0, v0, p2, w).cost, planCost + 1e-12);
}

// Regression: the open reference implementation accepts an analytic shot without checking the
// dynamic limits. Ours rejects the OBVP curve when it exceeds them.
TEST(ShotLimitCheckRegression, RejectsAShotThatExceedsTheLimits) {
  DynamicLimits L;  // 2 m/s, 3 m/s^2
  // Fast towards a goal 0.3 m ahead: stopping needs ~6.7 m/s^2.
  const Vec4 p0(0, 0, 1, 0.2), v0(2.0, 0, 0, 0), goal(0.3, 0, 1, 0.2);
  const ObvpSolution s = solveObvp(p0, v0, goal, 10.0);
  EXPECT_FALSE(shotWithinLimits(p0, v0, goal, s.duration, L, 0.131, 0.211));
  // A relaxed limit accepts it, and a calm start is accepted.
  DynamicLimits loose = L;
  loose.maxAcc = 100.0;
  loose.maxVel = 100.0;
  EXPECT_TRUE(shotWithinLimits(p0, v0, goal, s.duration, loose, 0.131, 0.211));
  const Vec4 calm(0.1, 0, 0, 0);
  // (With w_T = 10 the rest-to-rest optimum peaks at 6 / 3.6^(1/2) = 3.16 m/s^2 > a_max, so it is
  // rejected as is, and accepted when stretched.)
  const Vec4 far(1.5, 0, 1, 0.2);
  const double T = solveObvp(p0, calm, far, 10.0).duration;
  EXPECT_FALSE(shotWithinLimits(p0, calm, far, T, L, 0.131, 0.211));
  EXPECT_TRUE(shotWithinLimits(p0, calm, far, 1.3 * T, L, 0.131, 0.211));
  // The radius rate limit alone also rejects: a fast shrink to r_min.
  const Vec4 shrink(0, 0, 1, 0.211), goalSmall(0.05, 0, 1, 0.131);
  EXPECT_FALSE(shotWithinLimits(shrink, Vec4::Zero(), goalSmall, 0.1, L, 0.131, 0.211));
  // Leaving the radius range rejects too.
  EXPECT_FALSE(
      shotWithinLimits(Vec4(0, 0, 1, 0.14), Vec4(0, 0, 0, -0.25), Vec4(1, 0, 1, 0.14), 1.0, L, 0.131, 0.211));
}

}  // namespace
}  // namespace morphplan
