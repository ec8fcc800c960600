// The verdict covers the bodies between the checked poses (pipeline/sweep_bound.h): the sweep
// bound really bounds the body's motion, and a crossing the samples step over is caught.
#include <gtest/gtest.h>

#include <random>

#include "core/flatness.h"
#include "pipeline/planning_query.h"
#include "pipeline/sweep_bound.h"
#include "pipeline/trajectory_verifier.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/presets.h"

namespace morphplan {
namespace {

TEST(SweepBound, BoundsTheMotionOfEveryBodyPointOverTheInterval) {
  // Random quintic pieces with accelerations and jerks well beyond a flight's: the bound must
  // hold for the translation, the attitude (Frobenius, which bounds every point's rotation
  // about the origin) and the radius growth at every time inside the interval.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const SweptBody body{0.04, 0.3};
  int finite = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    TrajectoryPiece piece;
    piece.duration = 1.0;
    for (int k = 0; k < 6; ++k)
      for (int c = 0; c < 4; ++c) piece.coefficients(k, c) = u(rng) * (c == 3 ? 0.2 : 3.0) / (1 + k);
    piece.coefficients(0, 3) = 0.17;
    const PiecewiseTrajectory traj({piece});
    const double s0 = 0.5 * (1.0 + u(rng)) * 0.8, tau = 0.002 + 0.05 * (1.0 + u(rng));
    const double yaw = u(rng);
    const double bound = sweptDistanceBound(piece, s0, tau, yaw, body);
    if (!std::isfinite(bound)) continue;
    ++finite;
    const Eigen::Vector4d x0 = traj.evaluate(s0);
    const Eigen::Matrix3d r0 = attitudeFromAcceleration(traj.evaluate(s0, 2).head<3>(), yaw);
    for (int i = 1; i <= 50; ++i) {
      const double t = s0 + tau * i / 50.0;
      const Eigen::Vector4d x = traj.evaluate(t);
      const Eigen::Matrix3d r = attitudeFromAcceleration(traj.evaluate(t, 2).head<3>(), yaw);
      const double reach = std::max(std::hypot(x(3), body.halfHeight), body.payloadRadius);
      const double motion =
          (x.head<3>() - x0.head<3>()).norm() + (r - r0).norm() * reach + std::max(0.0, x(3) - x0(3));
      ASSERT_LE(motion, bound + 1e-12) << "trial " << trial << " t " << t;
    }
  }
  EXPECT_GT(finite, 1500) << "the bound was infinite too often to be tested";
}

TEST(SweepBound, ShrinksWithTheStep) {
  TrajectoryPiece piece;
  piece.duration = 2.0;
  piece.coefficients.row(0) << 1.0, 0.0, 1.0, 0.2;
  piece.coefficients.row(1) << 1.5, 0.2, 0.0, 0.01;
  piece.coefficients.row(3) << 0.3, -0.2, 0.1, 0.0;
  const SweptBody body{0.04, 0.0};
  const double a = sweptDistanceBound(piece, 0.5, 0.004, 0.0, body);
  const double b = sweptDistanceBound(piece, 0.5, 0.002, 0.0, body);
  EXPECT_GT(a, 0.0);
  EXPECT_LT(b, 0.55 * a);
  EXPECT_EQ(sweptDistanceBound(piece, 0.5, 0.0, 0.0, body), 0.0);
}

// Straight, constant speed through a thin full wall, with samples so far apart that every
// sampled pose is clear of it.
struct ThinWallCrossing {
  PlanningProblem problem;
  PiecewiseTrajectory trajectory;
  VerificationOptions coarse;
};

ThinWallCrossing thinWallCrossing() {
  const ScenePtr scene = test::sceneFromPrimitives(
      "thin_wall", {test::box({3.0, 0.0, 1.0}, {0.05, 6.0, 2.0})}, test::wallBounds(), 0.05);
  PipelineConfig cfg;
  cfg.path = "test";
  QueryOverrides q;
  q.start = Eigen::Vector3d(2.05, 0.0, 1.0);
  q.goal = Eigen::Vector3d(3.85, 0.0, 1.0);
  ThinWallCrossing c{makePlanningProblem(scene, test::testRobot(), cfg, q), {}, {}};
  TrajectoryPiece piece;
  piece.duration = 1.2;
  piece.coefficients.row(0) << q.start->transpose(), 0.211;
  piece.coefficients.row(1) << 1.5, 0.0, 0.0, 0.0;
  c.trajectory = PiecewiseTrajectory({piece});
  // Poses at x = 2.05, 2.65, 3.25, 3.85: each at least 1.4 cm clear of the wall.
  c.coarse.maxStep = 0.4;
  c.coarse.maxTravel = 1.0;
  return c;
}

TEST(SweptVerification, CatchesACrossingTheSamplesStepOver) {
  const ThinWallCrossing c = thinWallCrossing();
  VerificationOptions posesOnly = c.coarse;
  posesOnly.sweepTolerance = 0.0;
  // Without the sweep the poses alone miss the wall: that is what the swept check is for.
  EXPECT_TRUE(verifyTrajectory(c.problem, c.trajectory, posesOnly).passed);
  const VerificationResult v = verifyTrajectory(c.problem, c.trajectory, c.coarse);
  ASSERT_FALSE(v.passed);
  EXPECT_EQ(v.failedCheck, "collision") << v.message;
  // Reported where the body really touches (the refined pose just after the near contact).
  BodyPose pose;
  pose.position = v.position;
  pose.radius = 0.211;
  pose.rotation = attitudeFromAcceleration(c.trajectory.evaluate(v.time, 2).head<3>(), 0.0);
  EXPECT_TRUE(c.problem.collision.checker->inCollision(pose)) << v.message;
  // ... and it is the first contact: 6 mm earlier the body is clear.
  pose.position = c.trajectory.evaluate(v.time - 0.004).head<3>();
  EXPECT_FALSE(c.problem.collision.checker->inCollision(pose)) << v.message;
}

TEST(SweptVerification, PassesAClearFlightWithCoarseSamples) {
  ThinWallCrossing c = thinWallCrossing();
  // The same flight stopping about 4 cm short of the wall's voxels (the body's edge at x = 2.911).
  TrajectoryPiece piece = c.trajectory.pieces()[0];
  piece.duration = (2.70 - 2.05) / 1.5;
  c.trajectory = PiecewiseTrajectory({piece});
  c.problem.goalPosition = Eigen::Vector3d(2.70, 0.0, 1.0);
  const VerificationResult v = verifyTrajectory(c.problem, c.trajectory, c.coarse);
  EXPECT_TRUE(v.passed) << v.message;
}

}  // namespace
}  // namespace morphplan
