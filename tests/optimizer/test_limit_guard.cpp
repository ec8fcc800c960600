// Limits between samples: the polynomial extrema against dense brute-force sampling, the limit
// guard on random trajectories, and optimised plans on random scenes resampled at 1 ms (every
// limit the verifier checks holds exactly, not only at the verifier's 5 ms samples).
#include <gtest/gtest.h>

#include <random>

#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "plugins/optimizers/limit_guard.h"
#include "plugins/optimizers/minco.h"
#include "plugins/optimizers/polynomial_extrema.h"
#include "tests/factory/presets.h"
#include "tests/factory/problems.h"

namespace morphplan {
namespace {

Polynomial randomPolynomial(std::mt19937_64& rng, int degree) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Polynomial p(degree + 1);
  for (int k = 0; k <= degree; ++k) p(k) = u(rng);
  return p;
}

TEST(PolynomialExtrema, RootsAreTheSignChangesOfADenseSampling) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const Polynomial p = randomPolynomial(rng, 1 + trial % 8);
    const double a = -1.5, b = 1.5;
    const int n = 30000;
    std::vector<double> changes;
    double prev = evaluatePolynomial(p, a);
    for (int i = 1; i <= n; ++i) {
      const double t = a + (b - a) * i / n, f = evaluatePolynomial(p, t);
      if ((f < 0.0) != (prev < 0.0)) changes.push_back(t);
      prev = f;
    }
    const std::vector<double> roots = realRoots(p, a, b);
    // A double root touching zero between two grid points is invisible to the sampling: random
    // coefficients make that a measure-zero event, so the counts agree.
    ASSERT_EQ(roots.size(), changes.size()) << "trial " << trial;
    for (std::size_t i = 0; i < roots.size(); ++i) EXPECT_NEAR(roots[i], changes[i], 2.0 * (b - a) / n);
  }
}

TEST(PolynomialExtrema, RangeContainsEveryDenseSampleAndIsAttained) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Polynomial p = randomPolynomial(rng, 1 + trial % 8);
    const double a = 0.0, b = 0.5 + trial % 5;
    const PolynomialRange range = polynomialRange(p, a, b);
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i <= 20000; ++i) {
      const double f = evaluatePolynomial(p, a + (b - a) * i / 20000);
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
    const double scale = 1e-12 * (1.0 + std::abs(hi) + std::abs(lo));
    EXPECT_GE(range.max, hi - scale) << "trial " << trial;
    EXPECT_LE(range.min, lo + scale) << "trial " << trial;
    EXPECT_NEAR(evaluatePolynomial(p, range.argMax), range.max, scale);
    EXPECT_NEAR(evaluatePolynomial(p, range.argMin), range.min, scale);
    // Attained inside the interval, and the dense sampling comes close to it.
    EXPECT_LE(range.max - hi, 1e-6 * (1.0 + std::abs(hi)));
    EXPECT_GE(range.argMax, a);
    EXPECT_LE(range.argMax, b);
  }
}

/** Every limit at 1 ms samples; the first violation's description, or empty. */
std::string violationAt1ms(const PiecewiseTrajectory& traj, const LimitGuardSettings& s) {
  const double T = traj.duration(), eps = 1e-9;
  for (double t = 0.0;; t = std::min(T, t + 1e-3)) {
    const Eigen::Vector4d x = traj.evaluate(t), v = traj.evaluate(t, 1), a = traj.evaluate(t, 2);
    std::string what;
    if (s.radiusFree && (x(3) < s.rMin || x(3) > s.rMax)) what = "radius " + std::to_string(x(3));
    const double k = (1 + s.dynamicTolerance) * (1 + eps);
    if (v.head<3>().norm() > s.limits.maxVel * k) what = "speed";
    if (a.head<3>().norm() > s.limits.maxAcc * k) what = "acceleration";
    if (s.radiusFree && std::abs(v(3)) > s.limits.maxRadiusRate * k) what = "radius rate";
    if (s.radiusFree && std::abs(a(3)) > s.limits.maxRadiusAcc * k) what = "radius acceleration";
    if (!what.empty()) return what + " at t = " + std::to_string(t);
    if (t >= T) return "";
  }
}

// A rest-to-rest MINCO trajectory through random waypoints whose radii crowd both bounds, at
// durations that push the dynamic limits.
PiecewiseTrajectory randomTrajectory(std::mt19937_64& rng, double r0, double r1) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int pieces = 2 + static_cast<int>(u(rng) * 6);
  Minco4::BoundaryState head = Minco4::BoundaryState::Zero(), tail = Minco4::BoundaryState::Zero();
  head.row(0) << 0.0, 0.0, 1.0, r0;
  tail.row(0) << 2.0 * pieces, 0.0, 1.0, r1;
  Eigen::Matrix4Xd w(4, pieces - 1);
  for (int i = 0; i < pieces - 1; ++i)
    w.col(i) << 2.0 * (i + 1), 2.0 * u(rng) - 1.0, 1.0 + 0.5 * u(rng), u(rng) < 0.5 ? 0.131 : 0.211;
  Eigen::VectorXd durations(pieces);
  for (int i = 0; i < pieces; ++i) durations(i) = 0.6 + 1.2 * u(rng);
  Minco4 minco;
  minco.setConditions(head, tail, pieces);
  minco.setParameters(w, durations);
  std::vector<TrajectoryPiece> out(static_cast<std::size_t>(pieces));
  for (int i = 0; i < pieces; ++i) {
    out[i].duration = durations(i);
    out[i].coefficients = minco.coefficients().middleRows<6>(6 * i);
  }
  return PiecewiseTrajectory(std::move(out));
}

TEST(LimitGuard, RandomTrajectoriesEndInsideEveryLimitAt1msAlongTheSamePath) {
  std::mt19937_64 rng(5);
  LimitGuardSettings s;
  int radiusMapped = 0, dilated = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // Boundary radii at the bounds' neighbourhood: the bulges between waypoints overshoot.
    const double r0 = trial % 2 ? 0.2105 : 0.1315, r1 = trial % 3 ? 0.2108 : 0.1312;
    const PiecewiseTrajectory before = randomTrajectory(rng, r0, r1);
    PiecewiseTrajectory after = before;
    s.maxBoundaryRadiusShift = 1.0;  // this test is about the maps, not the boundary guard
    const LimitGuardReport report = enforceLimits(after, s);
    radiusMapped += report.radiusScale != 1.0 ? 1 : 0;
    dilated += report.timeDilation != 1.0 ? 1 : 0;
    EXPECT_TRUE(report.withinLimits) << "trial " << trial;
    EXPECT_EQ(violationAt1ms(after, s), "") << "trial " << trial;
    // The path is the same: position at t (before) = position at s t (after).
    EXPECT_NEAR(after.duration(), report.timeDilation * before.duration(), 1e-9);
    for (double t = 0.0; t < before.duration(); t += 0.01)
      ASSERT_LT((after.evaluate(report.timeDilation * t).head<3>() - before.evaluate(t).head<3>()).norm(),
                1e-9);
  }
  // The random set exercises both maps (else this test could not fail for them).
  EXPECT_GT(radiusMapped, 5);
  EXPECT_GT(dilated, 5);
}

TEST(LimitGuard, HeldStartStateIsNeverMoved) {
  // The random trajectories overshoot the radius range and the dynamic limits; with a held
  // start (a stitched replan) neither map may change r(0), r'(0) or the start's v, a, j.
  std::mt19937_64 rng(9);
  LimitGuardSettings s;
  s.holdStart = true;
  s.maxBoundaryRadiusShift = 1.0;
  int refusedMap = 0;
  for (int trial = 0; trial < 20; ++trial) {
    PiecewiseTrajectory t = randomTrajectory(rng, 0.2105, 0.1312);
    // Make the start move in r (and so be a held start in flight): a radius rate at t = 0.
    std::vector<TrajectoryPiece> pieces = t.pieces();
    pieces[0].coefficients(1, 3) += 0.05;
    t = PiecewiseTrajectory(pieces);
    const PiecewiseTrajectory before = t;
    const LimitGuardReport report = enforceLimits(t, s);
    if (report.before.minRadius < s.rMin || report.before.maxRadius > s.rMax) {
      ++refusedMap;
      EXPECT_EQ(report.radiusScale, 1.0);
      EXPECT_NE(report.note.find("start state is held"), std::string::npos) << report.note;
    }
    EXPECT_EQ(report.timeDilation, 1.0);
    for (int order = 0; order <= 3; ++order)
      EXPECT_EQ(t.evaluate(0.0, order), before.evaluate(0.0, order))
          << "trial " << trial << " order " << order;
  }
  EXPECT_GT(refusedMap, 5) << "the test should cover trajectories the map would have moved";
}

TEST(LimitGuard, LeavesATrajectoryInsideItsLimitsUntouched) {
  std::mt19937_64 rng(9);
  LimitGuardSettings s;
  s.limits.maxVel = s.limits.maxAcc = s.limits.maxRadiusRate = s.limits.maxRadiusAcc = 1e3;
  s.rMin = 0.0;
  s.rMax = 1.0;
  const PiecewiseTrajectory before = randomTrajectory(rng, 0.15, 0.2);
  PiecewiseTrajectory after = before;
  const LimitGuardReport report = enforceLimits(after, s);
  EXPECT_EQ(report.radiusScale, 1.0);
  EXPECT_EQ(report.timeDilation, 1.0);
  for (std::size_t i = 0; i < before.pieceCount(); ++i)
    EXPECT_EQ(after.pieces()[i].coefficients, before.pieces()[i].coefficients);
}

TEST(LimitGuard, RefusesToMoveTheBoundaryRadiusFarther) {
  // A radius that leaves r_max by 5 mm at the goal: the map would move the boundary radius.
  TrajectoryPiece piece;
  piece.duration = 10.0;
  piece.coefficients(0, 3) = 0.15;
  piece.coefficients(1, 3) = 0.0066;  // r(10) = 0.216
  PiecewiseTrajectory traj({piece});
  const LimitGuardReport report = enforceLimits(traj, LimitGuardSettings{});
  EXPECT_FALSE(report.withinLimits);
  EXPECT_NE(report.note.find("not mapped"), std::string::npos) << report.note;
}

// Plans of the shipped adaptive pipeline on random small narrow-gap scenes: every verified plan
// holds every limit at 1 ms resampling, exactly.
TEST(LimitGuard, OptimisedPlansOnRandomScenesHoldEveryLimitAt1ms) {
  const PluginRegistry registry = makeBuiltinRegistry();
  PipelineConfig cfg = test::shippedPipeline("shape_adaptive.yaml");
  cfg.frontendTimeBudgetS = cfg.optimizerTimeBudgetS = cfg.totalTimeBudgetS = 60.0;
  int checked = 0;
  for (std::uint64_t seed = 101; seed < 125; ++seed) {
    const ScenePtr scene =
        std::make_shared<Scene>(generateScene("narrow_gaps", seed, test::smallPresetOptions("narrow_gaps")));
    const PlanningProblem p = test::makeProblem(scene, cfg, seed);
    const PlanRunResult run = runPlanPipeline(p, cfg, registry);
    LimitGuardSettings s;
    s.rMin = p.lowerRadius();
    s.rMax = p.upperRadius();
    s.limits = p.limits;
    s.dynamicTolerance = 0.05;  // the shipped guard's (and the verifier's) tolerance
    if (run.optimizer.status != PlanStatus::Success) continue;
    // A verified plan passed the verifier's 1 mm / 5 % tolerances at 5 ms samples; here every
    // limit holds exactly at 1 ms. (An attempt that failed verification may be left outside
    // when the radius map would move a boundary radius by more than 1 mm; the guard says so.)
    if (!run.success()) {
      EXPECT_TRUE(violationAt1ms(run.optimizer.trajectory, s).empty() ||
                  run.optimizer.message.find("not mapped") != std::string::npos)
          << "seed " << seed << ": " << run.optimizer.message;
      continue;
    }
    EXPECT_EQ(violationAt1ms(run.optimizer.trajectory, s), "")
        << "seed " << seed << ": " << run.optimizer.message;
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

// Regression (issue #13, "failed by a hair"): Table I scene narrow_gaps seed 5741 (full size),
// adaptive, ended `radius_range (radius 0.2121 outside [0.1310, 0.2110] m)` after every retry.
// With the guard (polish, map, dilation) it verifies and holds every limit at 1 ms; without, the
// same failure.
TEST(LimitGuard, RegressionNarrowGaps5741RadiusRangeVerifies) {
  const std::uint64_t seed = 5741;
  const ScenePtr scene = std::make_shared<Scene>(generateScene("narrow_gaps", seed));
  PipelineConfig cfg = test::shippedPipeline("shape_adaptive.yaml");
  // Budgets no loaded machine reaches: the runs end on their tolerances (deterministic).
  cfg.frontendTimeBudgetS = cfg.optimizerTimeBudgetS = cfg.totalTimeBudgetS = 60.0;
  const PlanningProblem p = test::makeProblem(scene, cfg, seed);
  const PluginRegistry registry = makeBuiltinRegistry();
  const PlanRunResult run = runPlanPipeline(p, cfg, registry);
  ASSERT_TRUE(run.success()) << run.record.message;
  LimitGuardSettings s;
  s.rMin = p.lowerRadius();
  s.rMax = p.upperRadius();
  s.limits = p.limits;
  s.dynamicTolerance = 0.05;
  EXPECT_EQ(violationAt1ms(run.record.trajectory, s), "");
  cfg.optimizer.params["limit_guard"] = false;
  const PlanRunResult unguarded = runPlanPipeline(p, cfg, registry);
  EXPECT_EQ(unguarded.verification.failedCheck, "radius_range") << unguarded.record.message;
}

}  // namespace
}  // namespace morphplan
