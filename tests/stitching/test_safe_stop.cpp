// The safe stop: from random states in flight (|v| up to v_max, |a| up to a_max), braking to
// rest within the limits (exact polynomial extrema), joining the state with continuity,
// shrinking towards r_min, verified by the pipeline verifier in free space and re-checked by the
// test factory's independent FCL check; refused when a wall lies inside the braking distance.
#include <gtest/gtest.h>

#include <random>

#include "pipeline/safe_stop.h"
#include "plugins/optimizers/limit_guard.h"
#include "tests/factory/trajectory_recheck.h"
#include "tests/stitching/stitching_support.h"

namespace morphplan::test {
namespace {

// A random state in flight at `p`: speed up to v_max in a mostly horizontal direction, |a| up
// to aFraction a_max, a jerk of a few m/s^3, a radius rate within the limit and a radius far
// enough from the bound it moves towards to brake before it.
StitchState randomState(std::mt19937& rng, const PlanningProblem& pb, const Eigen::Vector3d& p,
                        double aFraction) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  auto direction = [&](double zScale) {
    Eigen::Vector3d d(u(rng), u(rng), zScale * u(rng));
    return Eigen::Vector3d(d.normalized());
  };
  StitchState s;
  s.timeS = 4.0;
  s.p = p;
  s.v = (unit(rng) < 0.3 ? 1.0 : unit(rng)) * pb.limits.maxVel * direction(0.2);
  s.a = aFraction * unit(rng) * pb.limits.maxAcc * direction(0.3);
  s.j = 3.0 * unit(rng) * direction(0.3);
  // A rate the radius can brake before its bound: twice the constant-deceleration distance.
  s.rDot = 0.8 * u(rng) * pb.limits.maxRadiusRate;
  const double room = s.rDot * s.rDot / pb.limits.maxRadiusAcc + 0.005;
  const double lo = pb.lowerRadius() + (s.rDot < 0.0 ? room : 0.0);
  const double hi = pb.upperRadius() - (s.rDot > 0.0 ? room : 0.0);
  s.r = lo + unit(rng) * (hi - lo);
  return s;
}

// The problem of the stop as the verifier sees it (start and goal where it starts and rests).
PlanningProblem stopProblem(const PlanningProblem& pb, const StitchState& s, const SafeStopResult& stop) {
  PlanningProblem q = pb;
  applyStartState(q, s);
  q.goalPosition = stop.restPosition;
  q.goalRadius = stop.restRadius;
  return q;
}

void expectAtRestWithinLimits(const PlanningProblem& pb, const StitchState& s, const SafeStopResult& stop,
                              double tolerance) {
  const PiecewiseTrajectory& t = stop.trajectory;
  ASSERT_FALSE(t.empty());
  const double T = t.duration();
  for (int order = 1; order <= 3; ++order)
    EXPECT_LT(t.evaluate(T, order).head<3>().norm(), 1e-9) << "order " << order << " at the end";
  EXPECT_LT(std::abs(t.evaluate(T, 1)(3)), 1e-9) << "radius rate at the end";
  EXPECT_LT((t.evaluate(T).head<3>() - stop.restPosition).norm(), 1e-12);
  const TrajectoryExtrema e = trajectoryExtrema(t);
  const double k = 1.0 + tolerance + 1e-9;
  EXPECT_LE(e.maxSpeed, k * std::max(pb.limits.maxVel, s.v.norm()));
  EXPECT_LE(e.maxAcc, k * pb.limits.maxAcc);
  EXPECT_LE(e.maxRadiusRate, k * pb.limits.maxRadiusRate);
  EXPECT_LE(e.maxRadiusAcc, k * pb.limits.maxRadiusAcc);
  EXPECT_GE(e.minRadius, pb.lowerRadius() - 1e-9);
  EXPECT_LE(e.maxRadius, pb.upperRadius() + 1e-9);
  EXPECT_LT(relativeJump(s, stateAt(t, 0.0, s.timeS)), 1e-9);
}

TEST(SafeStop, BrakesToRestWithinTheLimitsAndVerifiesInFreeSpace) {
  // The middle of the open scene: 3 m to the walls of the bounds sideways, 1 m up and down.
  const PlanningProblem pb =
      problemOn(openScene(), Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(5.0, 0.0, 1.0));
  std::mt19937 rng(12);
  int shrunk = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const StitchState s = randomState(rng, pb, Eigen::Vector3d(3.0, 0.0, 1.0), trial % 2 == 0 ? 0.5 : 1.0);
    const SafeStopResult stop = planSafeStop(pb, s);
    EXPECT_TRUE(stop.verified) << "trial " << trial << ": " << stop.reason;
    EXPECT_TRUE(stop.reason.empty());
    // A start at v_max accelerating outwards leaves v_max whatever follows: the verifier's 5 %.
    expectAtRestWithinLimits(pb, s, stop, 0.05);
    const RecheckResult re = recheckTrajectory(stopProblem(pb, s, stop), stop.trajectory);
    EXPECT_TRUE(re.passed) << "trial " << trial << ": " << re.failure;
    if (std::abs(stop.restRadius - pb.lowerRadius()) < 1e-9) ++shrunk;
  }
  EXPECT_GE(shrunk, 7) << "the stop should shrink to r_min while braking in free space";
}

TEST(SafeStop, KeepsTheLimitsExactlyFromAStartInsideThem) {
  const PlanningProblem pb =
      problemOn(openScene(), Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(5.0, 0.0, 1.0));
  StitchState s;
  s.p = Eigen::Vector3d(3.0, 0.0, 1.0);
  s.v = Eigen::Vector3d(0.8 * pb.limits.maxVel, 0.0, 0.0);
  s.a = Eigen::Vector3d(-0.3 * pb.limits.maxAcc, 0.5, 0.0);
  s.j = Eigen::Vector3d(0.0, -1.0, 0.0);
  s.r = pb.upperRadius();
  s.rDot = -0.1;
  const SafeStopResult stop = planSafeStop(pb, s);
  EXPECT_TRUE(stop.verified) << stop.reason;
  expectAtRestWithinLimits(pb, s, stop, 0.0);
}

TEST(SafeStop, HeldRadiusStaysHeld) {
  PlanningProblem pb = problemOn(openScene(), Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(5.0, 0.0, 1.0));
  pb.radiusMode = RadiusMode::MaxSize;
  std::mt19937 rng(3);
  StitchState s = randomState(rng, pb, Eigen::Vector3d(3.0, 0.0, 1.0), 0.5);
  s.r = pb.upperRadius();
  s.rDot = 0.0;
  const SafeStopResult stop = planSafeStop(pb, s);
  EXPECT_TRUE(stop.verified) << stop.reason;
  const TrajectoryExtrema e = trajectoryExtrema(stop.trajectory);
  EXPECT_NEAR(e.minRadius, pb.upperRadius(), 1e-12);
  EXPECT_NEAR(e.maxRadius, pb.upperRadius(), 1e-12);
}

TEST(SafeStop, StitchesOntoAPlannedTrajectory) {
  const PlanningProblem pb =
      problemOn(openScene(), Eigen::Vector3d(0.7, -2.0, 1.0), Eigen::Vector3d(5.3, 2.0, 1.0));
  const PlanRunResult first = plan(pb);
  ASSERT_TRUE(first.success()) << first.record.message;
  const PiecewiseTrajectory& committed = first.optimizer.trajectory;
  for (const double f : {0.2, 0.5}) {
    const double tc = f * committed.duration();
    const StitchState s = stateAt(committed, tc, 0.0);
    ASSERT_GT(s.v.norm(), 0.3);
    const SafeStopResult stop = planSafeStop(pb, s);
    EXPECT_TRUE(stop.verified) << stop.reason;
    EXPECT_LT(stitchDiscontinuity(committed, tc, stop.trajectory), 1e-9);
    expectAtRestWithinLimits(pb, s, stop, 0.05);
  }
}

TEST(SafeStop, FromRestStaysPut) {
  const PlanningProblem pb =
      problemOn(openScene(), Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(5.0, 0.0, 1.0));
  StitchState s;
  s.p = Eigen::Vector3d(3.0, 1.0, 1.0);
  s.r = pb.upperRadius();
  const SafeStopResult stop = planSafeStop(pb, s);
  EXPECT_TRUE(stop.verified) << stop.reason;
  EXPECT_LT((stop.restPosition - s.p).norm(), 1e-12);
}

TEST(SafeStop, RefusedWhenAWallIsInsideTheBrakingDistance) {
  // wallScene(): a wall at x = 3 (gap only at y = 0); flying at v_max towards it at y = 1.
  const PlanningProblem pb =
      problemOn(wallScene(), Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(5.0, 0.0, 1.0));
  StitchState s;
  s.v = Eigen::Vector3d(pb.limits.maxVel, 0.0, 0.0);
  s.r = pb.upperRadius();
  // Far from the wall the same brake verifies (so the refusal below is the wall's doing) ...
  s.p = Eigen::Vector3d(0.4, 1.0, 1.0);
  const SafeStopResult far = planSafeStop(pb, s);
  ASSERT_TRUE(far.verified) << far.reason;
  ASSERT_LT(far.restPosition.x(), 2.6) << "the test needs the far brake to stop short of the wall";
  const double brakingDistance = far.restPosition.x() - s.p.x();
  // ... and starting so that the wall is inside the braking distance, it is refused.
  s.p.x() = 3.0 - 0.5 * brakingDistance;
  const SafeStopResult near = planSafeStop(pb, s);
  EXPECT_FALSE(near.verified);
  EXPECT_NE(near.reason.find("collision"), std::string::npos) << near.reason;
  EXPECT_FALSE(near.trajectory.empty());
}

}  // namespace
}  // namespace morphplan::test
