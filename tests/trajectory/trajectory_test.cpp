// PiecewiseTrajectory: evaluation, location, validation, sampling.
#include "core/trajectory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.h"
#include "core/flatness.h"

namespace morphplan {
namespace {

/** A C^2 three-piece trajectory: random first piece, each next piece continuing the value,
 *  velocity and acceleration of the previous one with random higher coefficients. */
PiecewiseTrajectory makeTrajectory(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<TrajectoryPiece> pieces;
  const double durations[3] = {0.7, 1.3, 0.45};
  for (int i = 0; i < 3; ++i) {
    TrajectoryPiece piece;
    piece.duration = durations[i];
    for (int k = 0; k < 6; ++k)
      for (int c = 0; c < 4; ++c) piece.coefficients(k, c) = u(rng);
    if (i > 0) {
      const TrajectoryPiece& prev = pieces.back();
      const double T = prev.duration;
      for (int c = 0; c < 4; ++c) {
        double p = 0, v = 0, a = 0;
        for (int k = 0; k < 6; ++k) {
          p += prev.coefficients(k, c) * std::pow(T, k);
          if (k >= 1) v += k * prev.coefficients(k, c) * std::pow(T, k - 1);
          if (k >= 2) a += k * (k - 1) * prev.coefficients(k, c) * std::pow(T, k - 2);
        }
        piece.coefficients(0, c) = p;
        piece.coefficients(1, c) = v;
        piece.coefficients(2, c) = a / 2;
      }
    }
    pieces.push_back(piece);
  }
  return PiecewiseTrajectory(pieces);
}

TEST(PiecewiseTrajectory, DurationAndLocate) {
  const PiecewiseTrajectory traj = makeTrajectory(1);
  EXPECT_NEAR(traj.duration(), 2.45, 1e-15);
  EXPECT_EQ(traj.pieceCount(), 3u);
  std::size_t piece = 9;
  double local = -1;
  traj.locate(0.0, piece, local);
  EXPECT_EQ(piece, 0u);
  EXPECT_EQ(local, 0.0);
  traj.locate(0.7, piece, local);  // a boundary belongs to the later piece
  EXPECT_EQ(piece, 1u);
  EXPECT_NEAR(local, 0.0, 1e-15);
  traj.locate(1.5, piece, local);
  EXPECT_EQ(piece, 1u);
  EXPECT_NEAR(local, 0.8, 1e-14);
  traj.locate(2.45, piece, local);
  EXPECT_EQ(piece, 2u);
  EXPECT_NEAR(local, 0.45, 1e-14);
  traj.locate(10.0, piece, local);  // clamped
  EXPECT_EQ(piece, 2u);
  EXPECT_NEAR(local, 0.45, 1e-14);
  traj.locate(-3.0, piece, local);
  EXPECT_EQ(piece, 0u);
  EXPECT_EQ(local, 0.0);
}

TEST(PiecewiseTrajectory, EvaluatesThePolynomial) {
  TrajectoryPiece piece;
  piece.duration = 2.0;
  piece.coefficients.col(0) << 1, 2, 3, 4, 5, 6;  // x = 1 + 2t + 3t^2 + 4t^3 + 5t^4 + 6t^5
  const PiecewiseTrajectory traj({piece});
  const double t = 0.6;
  EXPECT_NEAR(traj.evaluate(t, 0)[0],
              1 + 2 * t + 3 * t * t + 4 * std::pow(t, 3) + 5 * std::pow(t, 4) + 6 * std::pow(t, 5), 1e-13);
  EXPECT_NEAR(traj.evaluate(t, 1)[0], 2 + 6 * t + 12 * t * t + 20 * std::pow(t, 3) + 30 * std::pow(t, 4),
              1e-13);
  EXPECT_NEAR(traj.evaluate(t, 2)[0], 6 + 24 * t + 60 * t * t + 120 * std::pow(t, 3), 1e-12);
  EXPECT_NEAR(traj.evaluate(t, 3)[0], 24 + 120 * t + 360 * t * t, 1e-12);
  EXPECT_NEAR(traj.evaluate(t, 4)[0], 120 + 720 * t, 1e-12);
  EXPECT_NEAR(traj.evaluate(t, 5)[0], 720, 1e-12);
  EXPECT_EQ(traj.evaluate(t, 6)[0], 0.0);
  EXPECT_EQ(traj.evaluate(t, 0)[1], 0.0);
  EXPECT_THROW(traj.evaluate(t, -1), std::invalid_argument);
}

TEST(PiecewiseTrajectory, DerivativesMatchFiniteDifferences) {
  const PiecewiseTrajectory traj = makeTrajectory(2);
  const double h = 1e-5;
  for (double t : {0.1, 0.5, 1.0, 1.9, 2.3}) {
    for (int order = 1; order <= 5; ++order) {
      const Eigen::Vector4d fd =
          (traj.evaluate(t + h, order - 1) - traj.evaluate(t - h, order - 1)) / (2 * h);
      const Eigen::Vector4d exact = traj.evaluate(t, order);
      EXPECT_LT((fd - exact).norm(), 1e-6 * (1 + exact.norm())) << "t " << t << " order " << order;
    }
  }
}

TEST(PiecewiseTrajectory, ContinuousUpToAccelerationAcrossPieces) {
  const PiecewiseTrajectory traj = makeTrajectory(3);
  const double eps = 1e-9;
  for (double boundary : {0.7, 2.0}) {
    for (int order = 0; order <= 2; ++order) {
      EXPECT_LT((traj.evaluate(boundary - eps, order) - traj.evaluate(boundary + eps, order)).norm(), 1e-6)
          << "boundary " << boundary << " order " << order;
    }
    // The random fixture is not C^3: jerk jumps, which proves the pieces really change there.
    EXPECT_GT((traj.evaluate(boundary - eps, 3) - traj.evaluate(boundary + eps, 3)).norm(), 1e-3);
  }
}

TEST(PiecewiseTrajectory, ConstructorRejectsBadPieces) {
  TrajectoryPiece good;
  good.duration = 1.0;
  TrajectoryPiece bad = good;
  bad.duration = 0.0;
  try {
    PiecewiseTrajectory({good, bad});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "trajectory.pieces[1].duration");
  }
  bad.duration = -1.0;
  EXPECT_THROW(PiecewiseTrajectory({bad}), InputError);
  bad.duration = std::nan("");
  EXPECT_THROW(PiecewiseTrajectory({bad}), InputError);
  bad.duration = INFINITY;
  EXPECT_THROW(PiecewiseTrajectory({bad}), InputError);
  bad = good;
  bad.coefficients(3, 2) = std::nan("");
  EXPECT_THROW(PiecewiseTrajectory({bad}), InputError);
  EXPECT_TRUE(PiecewiseTrajectory().empty());
  EXPECT_THROW(PiecewiseTrajectory().evaluate(0.0), std::logic_error);
  const PiecewiseTrajectory one({good});
  EXPECT_THROW(one.evaluate(std::nan("")), InputError);
}

TEST(SampleTrajectory, SamplesAtDtIncludingTheFinalTime) {
  const PiecewiseTrajectory traj = makeTrajectory(4);  // T = 2.45
  const std::vector<FlatSample> s = sampleTrajectory(traj, 0.01);
  ASSERT_EQ(s.size(), 246u);
  EXPECT_EQ(s.front().t, 0.0);
  EXPECT_NEAR(s[100].t, 1.0, 1e-15);
  EXPECT_EQ(s.back().t, traj.duration());
  EXPECT_NEAR(s[s.size() - 2].t, 2.44, 1e-12);
  // A duration that is a multiple of dt is not sampled twice at the end.
  TrajectoryPiece piece;
  piece.duration = 1.0;
  const std::vector<FlatSample> exact = sampleTrajectory(PiecewiseTrajectory({piece}), 0.1);
  ASSERT_EQ(exact.size(), 11u);
  EXPECT_NEAR(exact[9].t, 0.9, 1e-12);
  EXPECT_EQ(exact[10].t, 1.0);
  // Fields agree with evaluate().
  const FlatSample& m = s[123];
  const Eigen::Vector4d p = traj.evaluate(m.t, 0), v = traj.evaluate(m.t, 1), a = traj.evaluate(m.t, 2);
  EXPECT_EQ(m.p, p.head<3>());
  EXPECT_EQ(m.v, v.head<3>());
  EXPECT_EQ(m.a, a.head<3>());
  EXPECT_EQ(m.jerk, traj.evaluate(m.t, 3).head<3>());
  EXPECT_EQ(m.r, p[3]);
  EXPECT_EQ(m.rDot, v[3]);
  EXPECT_EQ(m.rDdot, a[3]);
  EXPECT_NEAR(m.q.norm(), 1.0, 1e-12);
  EXPECT_THROW(sampleTrajectory(traj, 0.0), InputError);
  EXPECT_THROW(sampleTrajectory(traj, -0.1), InputError);
  EXPECT_TRUE(sampleTrajectory(PiecewiseTrajectory(), 0.01).empty());
}

TEST(SampleTrajectory, QuaternionsStayInOneHemisphereAndMatchTheAttitude) {
  const PiecewiseTrajectory traj = makeTrajectory(5);
  const double yaw = 2.9;
  const std::vector<FlatSample> s = sampleTrajectory(traj, 0.01, yaw);
  EXPECT_GE(s.front().q[0], 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Quaterniond q(s[i].q[0], s[i].q[1], s[i].q[2], s[i].q[3]);
    EXPECT_LT((q.toRotationMatrix() - attitudeFromAcceleration(s[i].a, yaw)).norm(), 1e-12);
    EXPECT_LT((s[i].omega - bodyRatesFromJerk(s[i].a, s[i].jerk, yaw)).norm(), 1e-12);
    if (i > 0) {
      EXPECT_GE(s[i].q.dot(s[i - 1].q), 0.0);
    }
  }
}

}  // namespace
}  // namespace morphplan
