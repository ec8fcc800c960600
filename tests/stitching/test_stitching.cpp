// Stitched replans: stateAt / applyStartState / stitchDiscontinuity against independent
// derivatives, and replans from random commit times of planned trajectories through the whole
// plan pipeline (kinodynamic A*, MINCO shape-adaptive optimizer, exact verification) that must
// join the committed trajectory in p, v, a, j, r and r'.
#include <gtest/gtest.h>

#include <random>

#include "tests/stitching/stitching_support.h"

namespace morphplan::test {
namespace {

// A random C^2 two-piece quintic (any coefficients; continuity does not matter here).
PiecewiseTrajectory randomTrajectory(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<TrajectoryPiece> pieces(2);
  for (TrajectoryPiece& p : pieces) {
    p.duration = 1.0 + 0.5 * u(rng);
    for (int k = 0; k < 6; ++k)
      for (int c = 0; c < 4; ++c) p.coefficients(k, c) = u(rng);
  }
  return PiecewiseTrajectory(std::move(pieces));
}

TEST(Stitching, StateAtMatchesCentralDifferences) {
  std::mt19937 rng(4);
  const PiecewiseTrajectory t = randomTrajectory(rng);
  const double tc = 0.37, h = 1e-5;
  const StitchState s = stateAt(t, tc, 10.0);
  EXPECT_DOUBLE_EQ(s.timeS, 10.37);
  auto at = [&](double x) { return stateAt(t, x, 0.0); };
  EXPECT_LT((s.v - (at(tc + h).p - at(tc - h).p) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((s.a - (at(tc + h).v - at(tc - h).v) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((s.j - (at(tc + h).a - at(tc - h).a) / (2 * h)).norm(), 1e-5);
  EXPECT_NEAR(s.rDot, (at(tc + h).r - at(tc - h).r) / (2 * h), 1e-6);
  // Clamped into [0, T].
  EXPECT_DOUBLE_EQ(stateAt(t, 99.0, 0.0).timeS, t.duration());
}

TEST(Stitching, ApplyStartStateWritesEveryFieldAndHoldsTheStart) {
  StitchState s;
  s.timeS = 2.5;
  s.p = Eigen::Vector3d(1, 2, 3);
  s.v = Eigen::Vector3d(0.1, 0.2, 0.3);
  s.a = Eigen::Vector3d(-1, 0, 1);
  s.j = Eigen::Vector3d(4, 5, 6);
  s.r = 0.17;
  s.rDot = -0.02;
  PlanningProblem p;
  EXPECT_FALSE(p.holdsStartState());
  applyStartState(p, s);
  EXPECT_EQ(p.startPosition, s.p);
  EXPECT_EQ(p.startVelocity, s.v);
  EXPECT_EQ(p.startAcceleration, s.a);
  EXPECT_EQ(p.startJerk, s.j);
  EXPECT_EQ(p.startRadius, s.r);
  EXPECT_EQ(p.startRadiusRate, s.rDot);
  EXPECT_EQ(p.startTimeS, s.timeS);
  EXPECT_TRUE(p.holdsStartState());
  // Held even from rest (a stitched start at rest keeps its zero jerk).
  PlanningProblem rest;
  applyStartState(rest, StitchState{});
  EXPECT_TRUE(rest.holdsStartState());
}

TEST(Stitching, DiscontinuityIsTheLargestJump) {
  std::mt19937 rng(8);
  const PiecewiseTrajectory from = randomTrajectory(rng);
  const double tc = 0.8;
  // `to` starts where `from` is at tc (a re-expansion of the same polynomial), then each
  // quantity is perturbed alone: the measure must report exactly that jump.
  std::vector<TrajectoryPiece> pieces(1);
  std::size_t idx = 0;
  double local = 0.0;
  from.locate(tc, idx, local);
  const TrajectoryPiece& src = from.pieces()[idx];
  pieces[0].duration = 0.5;
  for (int k = 0; k < 6; ++k) {
    // Taylor shift: coefficient k of p(local + s) is sum_m C(m, k) c_m local^(m - k).
    Eigen::RowVector4d c = Eigen::RowVector4d::Zero();
    for (int m = k; m < 6; ++m) {
      double binom = 1.0;
      for (int i = 0; i < k; ++i) binom = binom * (m - i) / (i + 1);
      c += binom * std::pow(local, m - k) * src.coefficients.row(m);
    }
    pieces[0].coefficients.row(k) = c;
  }
  const PiecewiseTrajectory same(pieces);
  EXPECT_LT(stitchDiscontinuity(from, tc, same), 1e-12);
  const double factorial[4] = {1, 1, 2, 6};
  for (int order = 0; order < 4; ++order)
    for (int col = 0; col < 4; ++col) {
      if (col == 3 && order > 1) continue;  // r'' and r''' are not stitched
      std::vector<TrajectoryPiece> bumped = pieces;
      bumped[0].coefficients(order, col) += 0.25 / factorial[order];
      EXPECT_NEAR(stitchDiscontinuity(from, tc, PiecewiseTrajectory(bumped)), 0.25, 1e-12)
          << "order " << order << " column " << col;
    }
}

// Replans from random commit times of a planned trajectory, through the whole pipeline, with the
// committed trajectory's state at the commit time as start: every verified replan joins it.
void checkReplans(const ScenePtr& scene, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                  const Eigen::Vector3d& replanGoal, std::uint64_t seed) {
  const PlanningProblem base = problemOn(scene, start, goal);
  const PlanRunResult first = plan(base);
  ASSERT_TRUE(first.success()) << first.record.message;
  const PiecewiseTrajectory& committed = first.optimizer.trajectory;
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> u(0.1, 0.8);
  int verified = 0, moving = 0;
  for (int k = 0; k < 3; ++k) {
    const double tc = u(rng) * committed.duration();
    const StitchState s = stateAt(committed, tc, 0.0);
    if (s.a.norm() > 1e-3 && s.j.norm() > 1e-3) ++moving;
    PlanningProblem replan = base;
    replan.goalPosition = replanGoal;
    applyStartState(replan, s);
    const PlanRunResult r = plan(replan);
    if (!r.success()) continue;
    ++verified;
    const PiecewiseTrajectory& next = r.optimizer.trajectory;
    EXPECT_LT(relativeJump(s, stateAt(next, 0.0, 0.0)), 1e-6) << "commit time " << tc;
    EXPECT_LT(stitchDiscontinuity(committed, tc, next), 1e-6 * (1.0 + s.p.norm() + s.j.norm()));
  }
  EXPECT_GE(verified, 2) << "too few replans verified for the test to mean much";
  EXPECT_GE(moving, 2) << "the commit states should be in flight (non-zero a and j)";
}

TEST(Stitching, ReplansThroughThePipelineJoinWithContinuityInFreeSpace) {
  checkReplans(openScene(), Eigen::Vector3d(0.7, -2.0, 1.0), Eigen::Vector3d(5.3, 2.0, 1.0),
               Eigen::Vector3d(5.0, -1.5, 1.2), 3);
}

TEST(Stitching, ReplansThroughThePipelineJoinWithContinuityThroughTheGap) {
  // The committed trajectory shrinks for the gap: radius rates are non-zero at some commits.
  checkReplans(wallScene(), Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(5.0, 0.0, 1.0),
               Eigen::Vector3d(5.0, 0.3, 1.0), 5);
}

}  // namespace
}  // namespace morphplan::test
