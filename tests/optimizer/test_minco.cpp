// MINCO core: the banded solve, the minimum-jerk coefficients against independent references
// (closed-form single quintic, dense KKT of the constrained jerk-energy QP), and the energy
// gradients through the solve against central finite differences.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "plugins/optimizers/minco.h"
#include "plugins/optimizers/time_map.h"

namespace morphplan {
namespace {

Minco4::BoundaryState randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Minco4::BoundaryState s;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) s(i, j) = u(rng) * (i == 0 ? 3.0 : 1.0);
  return s;
}

// Jerk-energy Hessian of one quintic piece over [0, T]: E = c^T Q c.
Eigen::Matrix<double, 6, 6> jerkGram(double T) {
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Zero();
  auto d3 = [](int k) { return k < 3 ? 0.0 : double(k * (k - 1) * (k - 2)); };
  for (int i = 3; i < 6; ++i)
    for (int j = 3; j < 6; ++j) {
      const int p = i + j - 5;
      Q(i, j) = d3(i) * d3(j) * std::pow(T, p) / p;
    }
  return Q;
}

Eigen::Matrix<double, 6, 1> basis(double t, int order) {
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = order; k < 6; ++k) {
    double f = 1.0;
    for (int m = 0; m < order; ++m) f *= (k - m);
    b(k) = f * std::pow(t, k - order);
  }
  return b;
}

TEST(BandedSystem, SolveAndAdjointMatchDenseLu) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 15, lo = 3, up = 2;
  BandedSystem band;
  band.create(n, lo, up);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - lo); j <= std::min(n - 1, i + up); ++j) {
      const double v = u(rng) + (i == j ? 5.0 : 0.0);
      band(i, j) = v;
      dense(i, j) = v;
    }
  MincoCoefficients b = MincoCoefficients::Random(n, 4);
  MincoCoefficients x = b, y = b;
  band.factorize();
  band.solve(x);
  band.solveAdjoint(y);
  EXPECT_LT((dense * x - b).norm(), 1e-10);
  EXPECT_LT((dense.transpose() * y - b).norm(), 1e-10);
}

TEST(TimeMap, InverseAndDerivative) {
  for (double tau : {-3.0, -0.7, -1e-3, 0.0, 1e-3, 0.4, 2.5}) {
    const double T = durationFromTau(tau);
    EXPECT_GT(T, 0.0);
    EXPECT_NEAR(tauFromDuration(T), tau, 1e-9);
    const double h = 1e-6;
    const double fd = (durationFromTau(tau + h) - durationFromTau(tau - h)) / (2 * h);
    if (std::abs(tau) > 1e-5) {
      EXPECT_NEAR(durationGradient(tau), fd, 1e-6);
    }
  }
  EXPECT_NEAR(durationGradient(0.0), 1.0, 1e-12);
}

TEST(Minco4, SinglePieceIsTheClosedFormQuintic) {
  std::mt19937 rng(11);
  const auto head = randomState(rng), tail = randomState(rng);
  const double T = 1.7;
  Minco4 m;
  m.setConditions(head, tail, 1);
  m.setParameters(Eigen::Matrix4Xd(4, 0), Eigen::VectorXd::Constant(1, T));
  Eigen::Matrix<double, 6, 6> A;
  for (int k = 0; k < 3; ++k) {
    A.row(k) = basis(0.0, k).transpose();
    A.row(3 + k) = basis(T, k).transpose();
  }
  Eigen::Matrix<double, 6, 4> b;
  b << head, tail;
  const Eigen::Matrix<double, 6, 4> ref = A.fullPivLu().solve(b);
  EXPECT_LT((m.coefficients() - ref).norm(), 1e-9 * (1.0 + ref.norm()));
}

TEST(Minco4, MatchesDenseKktOfTheJerkEnergyProblem) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0), ut(0.4, 2.0);
  const int M = 5;
  const auto head = randomState(rng), tail = randomState(rng);
  Eigen::Matrix4Xd q(4, M - 1);
  for (int i = 0; i < M - 1; ++i)
    for (int j = 0; j < 4; ++j) q(j, i) = u(rng);
  Eigen::VectorXd T(M);
  for (int i = 0; i < M; ++i) T(i) = ut(rng);
  Minco4 m;
  m.setConditions(head, tail, M);
  m.setParameters(q, T);

  // min sum c_i^T Q_i c_i subject to boundary states, waypoints and C^2 continuity only: the
  // minimiser must be the MINCO solution (optimality adds the jerk/snap continuity).
  const int nv = 6 * M, nc = 6 + (M - 1) * 4;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nv, nv), C = Eigen::MatrixXd::Zero(nc, nv);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(nc, 4);
  for (int i = 0; i < M; ++i) H.block<6, 6>(6 * i, 6 * i) = 2.0 * jerkGram(T(i));
  int row = 0;
  for (int k = 0; k < 3; ++k, ++row) {
    C.block<1, 6>(row, 0) = basis(0.0, k).transpose();
    d.row(row) = head.row(k);
  }
  for (int i = 0; i < M - 1; ++i) {
    C.block<1, 6>(row, 6 * i) = basis(T(i), 0).transpose();
    d.row(row++) = q.col(i).transpose();
    for (int k = 0; k < 3; ++k, ++row) {
      C.block<1, 6>(row, 6 * i) = basis(T(i), k).transpose();
      C.block<1, 6>(row, 6 * i + 6) = -basis(0.0, k).transpose();
    }
  }
  for (int k = 0; k < 3; ++k, ++row) {
    C.block<1, 6>(row, 6 * (M - 1)) = basis(T(M - 1), k).transpose();
    d.row(row) = tail.row(k);
  }
  ASSERT_EQ(row, nc);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv + nc, nv + nc);
  K.topLeftCorner(nv, nv) = H;
  K.topRightCorner(nv, nc) = C.transpose();
  K.bottomLeftCorner(nc, nv) = C;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nv + nc, 4);
  rhs.bottomRows(nc) = d;
  const Eigen::MatrixXd sol = K.fullPivLu().solve(rhs);
  const Eigen::MatrixXd ref = sol.topRows(nv);
  EXPECT_LT((m.coefficients() - ref).norm(), 1e-7 * (1.0 + ref.norm()));

  // And its energy equals the QP objective.
  double e = 0.0;
  for (int j = 0; j < 4; ++j) e += 0.5 * ref.col(j).dot(H * ref.col(j));
  EXPECT_NEAR(m.energy(Eigen::Vector4d::Ones()), e, 1e-8 * (1.0 + e));
}

// The energy gradient through the solve against central differences, for M pieces; with
// `fixJerk` the head jerk is fixed too (the stitched head: C^3 first joint).
void checkEnergyGradient(std::mt19937& rng, int M, bool fixJerk) {
  std::uniform_real_distribution<double> u(-2.0, 2.0), ut(0.5, 1.5);
  {
    const auto head = randomState(rng), tail = randomState(rng);
    const Eigen::RowVector4d jerk = 2.0 * Eigen::RowVector4d::Random();
    Eigen::Matrix4Xd q(4, M - 1);
    for (int i = 0; i < M - 1; ++i)
      for (int j = 0; j < 4; ++j) q(j, i) = u(rng);
    Eigen::VectorXd T(M);
    for (int i = 0; i < M; ++i) T(i) = ut(rng);
    const Eigen::Vector4d w(1.0, 1.0, 1.0, 2.5);
    Minco4 m;
    if (fixJerk)
      m.setConditions(head, jerk, tail, M);
    else
      m.setConditions(head, tail, M);
    auto energyAt = [&](const Eigen::Matrix4Xd& qq, const Eigen::VectorXd& tt) {
      m.setParameters(qq, tt);
      return m.energy(w);
    };
    m.setParameters(q, T);
    MincoCoefficients gc = MincoCoefficients::Zero(6 * M, 4);
    Eigen::VectorXd gt = Eigen::VectorXd::Zero(M);
    m.addEnergyGradByCoeffs(w, gc);
    m.addEnergyGradByTimes(w, gt);
    Eigen::Matrix4Xd gq;
    Eigen::VectorXd gT;
    m.propagateGradient(gc, gt, gq, gT);
    const double h = 1e-6;
    for (int i = 0; i < M - 1; ++i)
      for (int j = 0; j < 4; ++j) {
        Eigen::Matrix4Xd qp = q, qm = q;
        qp(j, i) += h;
        qm(j, i) -= h;
        const double fd = (energyAt(qp, T) - energyAt(qm, T)) / (2 * h);
        EXPECT_NEAR(gq(j, i), fd, 1e-5 * (1.0 + std::abs(fd)))
            << "M " << M << " jerk " << fixJerk << " waypoint " << i << "," << j;
      }
    for (int i = 0; i < M; ++i) {
      Eigen::VectorXd tp = T, tm = T;
      tp(i) += h;
      tm(i) -= h;
      const double fd = (energyAt(q, tp) - energyAt(q, tm)) / (2 * h);
      EXPECT_NEAR(gT(i), fd, 1e-5 * (1.0 + std::abs(fd)))
          << "M " << M << " jerk " << fixJerk << " time " << i;
    }
  }
}

TEST(Minco4, EnergyGradientMatchesFiniteDifferences) {
  std::mt19937 rng(21);
  for (int M : {1, 2, 4, 9}) checkEnergyGradient(rng, M, false);
}

TEST(Minco4, FixedHeadJerkEnergyGradientMatchesFiniteDifferences) {
  std::mt19937 rng(23);
  for (int M : {2, 3, 4, 9}) checkEnergyGradient(rng, M, true);
}

// The fixed-jerk head against a dense solve of its defining conditions written independently:
// head p, v, a, j; at the first joint the waypoint and C^3 continuity; at the others the
// waypoint and C^4; tail p, v, a. Then the conditions themselves on the result.
TEST(Minco4, FixedHeadJerkMatchesDenseConditions) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-2.0, 2.0), ut(0.2, 2.5);
  for (int M : {2, 3, 6}) {
    const auto head = randomState(rng), tail = randomState(rng);
    const Eigen::RowVector4d jerk = 3.0 * Eigen::RowVector4d::Random();
    Eigen::Matrix4Xd q(4, M - 1);
    for (int i = 0; i < M - 1; ++i)
      for (int j = 0; j < 4; ++j) q(j, i) = u(rng);
    Eigen::VectorXd T(M);
    for (int i = 0; i < M; ++i) T(i) = ut(rng);
    Minco4 m;
    m.setConditions(head, jerk, tail, M);
    m.setParameters(q, T);
    ASSERT_TRUE(m.headJerkFixed());

    const int nv = 6 * M;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(nv, nv), d = Eigen::MatrixXd::Zero(nv, 4);
    int row = 0;
    for (int k = 0; k < 4; ++k, ++row) {
      C.block<1, 6>(row, 0) = basis(0.0, k).transpose();
      d.row(row) = k < 3 ? Eigen::RowVector4d(head.row(k)) : jerk;
    }
    for (int i = 0; i < M - 1; ++i) {
      C.block<1, 6>(row, 6 * i) = basis(T(i), 0).transpose();
      d.row(row++) = q.col(i).transpose();
      for (int k = 0; k < (i == 0 ? 4 : 5); ++k, ++row) {
        C.block<1, 6>(row, 6 * i) = basis(T(i), k).transpose();
        C.block<1, 6>(row, 6 * i + 6) = -basis(0.0, k).transpose();
      }
    }
    for (int k = 0; k < 3; ++k, ++row) {
      C.block<1, 6>(row, 6 * (M - 1)) = basis(T(M - 1), k).transpose();
      d.row(row) = tail.row(k);
    }
    ASSERT_EQ(row, nv);
    const Eigen::MatrixXd ref = C.fullPivLu().solve(d);
    ASSERT_LT((C * ref - d).norm(), 1e-8 * (1.0 + d.norm()));
    EXPECT_LT((m.coefficients() - ref).norm(), 1e-7 * (1.0 + ref.norm())) << "M " << M;
    // The head really carries the jerk, and the first joint's snap is free (it jumps).
    const Eigen::RowVector4d j0 = 6.0 * m.coefficients().row(3);
    EXPECT_LT((j0 - jerk).norm(), 1e-9 * (1.0 + jerk.norm()));
  }
}

}  // namespace
}  // namespace morphplan
