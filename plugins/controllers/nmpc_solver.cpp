#include "plugins/controllers/nmpc_solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>

namespace morphplan {

namespace {

using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;

NmpcInput clampInput(const NmpcInput& u, const NmpcInput& lo, const NmpcInput& hi) {
  return u.cwiseMax(lo).cwiseMin(hi);
}

double stageCost(const NmpcState& dx, const NmpcInput& du, const NmpcState& q, const NmpcInput& r) {
  return dx.dot(q.cwiseProduct(dx)) + du.dot(r.cwiseProduct(du));
}

}  // namespace

const char* toString(NmpcSolveStatus status) {
  switch (status) {
    case NmpcSolveStatus::Converged: return "converged";
    case NmpcSolveStatus::IterationLimit: return "iteration_limit";
    case NmpcSolveStatus::Timeout: return "timeout";
    case NmpcSolveStatus::Stalled: return "stalled";
  }
  return "unknown";
}

NmpcState NmpcWeights::stateDiagonal() const {
  NmpcState d;
  d << position, velocity, attitude, rates;
  return d;
}

double NmpcProblem::cost(const NmpcState& x0, const std::vector<NmpcInput>& inputs) const {
  const NmpcState q = weights.stateDiagonal();
  NmpcState x = x0;
  double J = 0.0;
  for (int i = 0; i < horizon; ++i) {
    J += stageCost(x - stateReference[i], inputs[i] - inputReference[i], q, weights.input);
    x = model.step(x, inputs[i], stepSeconds);
  }
  const NmpcState dx = x - stateReference[horizon];
  return J + weights.terminalScale * dx.dot(q.cwiseProduct(dx));
}

bool solveBoxQp(const Eigen::Matrix4d& H, const Eigen::Vector4d& g, const Eigen::Vector4d& lo,
                const Eigen::Vector4d& hi, Eigen::Vector4d& x, Eigen::Matrix<bool, 4, 1>& free) {
  auto objective = [&](const Eigen::Vector4d& y) { return 0.5 * y.dot(H * y) + g.dot(y); };
  auto freeSet = [&](const Eigen::Vector4d& y, const Eigen::Vector4d& grad) {
    Eigen::Matrix<bool, 4, 1> f;
    for (int i = 0; i < 4; ++i) {
      const double span = 1e-12 * (1.0 + std::abs(hi(i) - lo(i)));
      f(i) = !((y(i) <= lo(i) + span && grad(i) > 0.0) || (y(i) >= hi(i) - span && grad(i) < 0.0));
    }
    return f;
  };
  x = x.cwiseMax(lo).cwiseMin(hi);
  double fx = objective(x);
  for (int it = 0; it < 60; ++it) {
    const Eigen::Vector4d grad = H * x + g;
    free = freeSet(x, grad);
    const int nf = static_cast<int>(free.count());
    if (nf == 0) return true;
    SmallMatrix Hff = SmallMatrix::Zero(nf, nf);
    SmallVector gf = SmallVector::Zero(nf);
    int idx[4];
    for (int i = 0, c = 0; i < 4; ++i) {
      if (free(i)) idx[c++] = i;
    }
    for (int a = 0; a < nf; ++a) {
      gf(a) = grad(idx[a]);
      for (int b = 0; b < nf; ++b) Hff(a, b) = H(idx[a], idx[b]);
    }
    if (gf.norm() < 1e-13 * (1.0 + g.norm())) return true;
    Eigen::LLT<SmallMatrix> llt(Hff);
    if (llt.info() != Eigen::Success) return false;
    const SmallVector df = llt.solve(-gf);
    Eigen::Vector4d d = Eigen::Vector4d::Zero();
    for (int a = 0; a < nf; ++a) d(idx[a]) = df(a);
    double alpha = 1.0;
    bool moved = false;
    for (int ls = 0; ls < 30; ++ls) {
      const Eigen::Vector4d xn = (x + alpha * d).cwiseMax(lo).cwiseMin(hi);
      const double fn = objective(xn);
      if (fn <= fx + 1e-4 * grad.dot(xn - x)) {
        moved = (xn - x).norm() > 1e-15 * (1.0 + x.norm());
        x = xn;
        fx = fn;
        break;
      }
      alpha *= 0.5;
    }
    if (!moved) break;
  }
  free = freeSet(x, H * x + g);
  return true;
}

void NmpcSolver::initialize(const NmpcProblem& problem, const NmpcState& x0) {
  const int N = problem.horizon;
  u_.assign(N, NmpcInput::Zero());
  for (int i = 0; i < N; ++i)
    u_[i] = clampInput(problem.inputReference[i], problem.inputMin, problem.inputMax);
  x_.assign(N + 1, x0);
  A_.resize(N);
  B_.resize(N);
  k_.assign(N, NmpcInput::Zero());
  K_.assign(N, Eigen::Matrix<double, kNmpcInputs, kNmpcStates>::Zero());
  uTrial_ = u_;
  xTrial_ = x_;
  rollout(problem, x0);
}

void NmpcSolver::shift(double stages) {
  if (u_.empty() || stages <= 0.0) return;
  const int N = static_cast<int>(u_.size());
  std::vector<NmpcInput> shifted(N);
  for (int i = 0; i < N; ++i) {
    const double s = std::min(static_cast<double>(N - 1), i + stages);
    const int a = static_cast<int>(std::floor(s));
    const int b = std::min(N - 1, a + 1);
    const double w = s - a;
    shifted[i] = (1.0 - w) * u_[a] + w * u_[b];
  }
  u_ = shifted;
}

double NmpcSolver::rollout(const NmpcProblem& problem, const NmpcState& x0) {
  const NmpcState q = problem.weights.stateDiagonal();
  x_[0] = x0;
  double J = 0.0;
  for (int i = 0; i < problem.horizon; ++i) {
    J += stageCost(x_[i] - problem.stateReference[i], u_[i] - problem.inputReference[i], q,
                   problem.weights.input);
    x_[i + 1] = problem.model.stepWithJacobians(x_[i], u_[i], problem.stepSeconds, A_[i], B_[i]);
  }
  const NmpcState dx = x_[problem.horizon] - problem.stateReference[problem.horizon];
  return J + problem.weights.terminalScale * dx.dot(q.cwiseProduct(dx));
}

bool NmpcSolver::backwardPass(const NmpcProblem& problem, double regularisation, double& dV1, double& dV2) {
  const int N = problem.horizon;
  const NmpcState q2 = 2.0 * problem.weights.stateDiagonal();
  const NmpcInput r2 = 2.0 * problem.weights.input;
  NmpcStateMatrix V = (problem.weights.terminalScale * q2).asDiagonal();
  NmpcState v = V * (x_[N] - problem.stateReference[N]);
  dV1 = 0.0;
  dV2 = 0.0;
  for (int i = N - 1; i >= 0; --i) {
    const NmpcStateMatrix& A = A_[i];
    const NmpcInputMatrix& B = B_[i];
    const NmpcState Qx = q2.cwiseProduct(x_[i] - problem.stateReference[i]) + A.transpose() * v;
    const NmpcInput Qu = r2.cwiseProduct(u_[i] - problem.inputReference[i]) + B.transpose() * v;
    const NmpcStateMatrix VA = V * A;
    const NmpcInputMatrix VB = V * B;
    NmpcStateMatrix Qxx = A.transpose() * VA;
    Qxx.diagonal() += q2;
    Eigen::Matrix4d Quu = B.transpose() * VB;
    Quu.diagonal() += r2 + NmpcInput::Constant(regularisation);
    const Eigen::Matrix<double, kNmpcInputs, kNmpcStates> Qux = B.transpose() * VA;

    Eigen::Vector4d k = k_[i];
    Eigen::Matrix<bool, 4, 1> free;
    if (!solveBoxQp(Quu, Qu, problem.inputMin - u_[i], problem.inputMax - u_[i], k, free)) return false;
    Eigen::Matrix<double, kNmpcInputs, kNmpcStates> K =
        Eigen::Matrix<double, kNmpcInputs, kNmpcStates>::Zero();
    const int nf = static_cast<int>(free.count());
    if (nf > 0) {
      int idx[4];
      for (int a = 0, c = 0; a < 4; ++a) {
        if (free(a)) idx[c++] = a;
      }
      SmallMatrix Hff = SmallMatrix::Zero(nf, nf);
      Eigen::Matrix<double, Eigen::Dynamic, kNmpcStates, 0, 4, kNmpcStates> Qf =
          Eigen::Matrix<double, Eigen::Dynamic, kNmpcStates, 0, 4, kNmpcStates>::Zero(nf, kNmpcStates);
      for (int a = 0; a < nf; ++a) {
        Qf.row(a) = Qux.row(idx[a]);
        for (int b = 0; b < nf; ++b) Hff(a, b) = Quu(idx[a], idx[b]);
      }
      Eigen::LLT<SmallMatrix> llt(Hff);
      if (llt.info() != Eigen::Success) return false;
      const Eigen::Matrix<double, Eigen::Dynamic, kNmpcStates, 0, 4, kNmpcStates> Kf = llt.solve(-Qf);
      for (int a = 0; a < nf; ++a) K.row(idx[a]) = Kf.row(a);
    }
    k_[i] = k;
    K_[i] = K;
    dV1 += k.dot(Qu);
    dV2 += 0.5 * k.dot(Quu * k);
    const Eigen::Matrix<double, kNmpcInputs, kNmpcStates> QuuK = Quu * K;
    v = Qx + K.transpose() * (Quu * k) + K.transpose() * Qu + Qux.transpose() * k;
    V = Qxx + K.transpose() * QuuK + K.transpose() * Qux + Qux.transpose() * K;
    V = 0.5 * (V + V.transpose()).eval();
  }
  return true;
}

NmpcSolveStats NmpcSolver::solve(const NmpcProblem& problem, const NmpcState& x0, int maxIterations,
                                 double tolerance, double timeBudgetS) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const bool timed = timeBudgetS > 0.0;
  const auto deadline =
      timed ? t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeBudgetS))
            : t0;
  auto outOfTime = [&] { return timed && Clock::now() >= deadline; };
  NmpcSolveStats stats;
  auto done = [&](NmpcSolveStatus status, double cost) {
    stats.status = status;
    stats.converged = status == NmpcSolveStatus::Converged;
    stats.cost = cost;
    stats.wallTimeS = std::chrono::duration<double>(Clock::now() - t0).count();
    return stats;
  };
  if (!initialized(problem.horizon)) initialize(problem, x0);
  for (auto& u : u_) u = clampInput(u, problem.inputMin, problem.inputMax);
  double J = rollout(problem, x0);
  const NmpcState q = problem.weights.stateDiagonal();
  double regularisation = 0.0;
  for (int it = 0; it < maxIterations; ++it) {
    if (outOfTime()) return done(NmpcSolveStatus::Timeout, J);
    double dV1 = 0.0, dV2 = 0.0;
    bool ok = backwardPass(problem, regularisation, dV1, dV2);
    stats.iterations = it + 1;
    stats.expectedDecrease = -(dV1 + dV2);
    if (ok && stats.expectedDecrease < tolerance * (1.0 + std::abs(J)))
      return done(NmpcSolveStatus::Converged, J);
    bool accepted = false;
    if (ok) {
      double alpha = 1.0;
      for (int ls = 0; ls < 12 && !accepted; ++ls, alpha *= 0.5) {
        // The nominal (u_, x_) is still the last accepted iterate: stopping here is safe.
        if (outOfTime()) return done(NmpcSolveStatus::Timeout, J);
        xTrial_[0] = x0;
        double Jn = 0.0;
        for (int i = 0; i < problem.horizon; ++i) {
          uTrial_[i] = clampInput(u_[i] + alpha * k_[i] + K_[i] * (xTrial_[i] - x_[i]), problem.inputMin,
                                  problem.inputMax);
          Jn += stageCost(xTrial_[i] - problem.stateReference[i], uTrial_[i] - problem.inputReference[i], q,
                          problem.weights.input);
          xTrial_[i + 1] = problem.model.step(xTrial_[i], uTrial_[i], problem.stepSeconds);
        }
        const NmpcState dx = xTrial_[problem.horizon] - problem.stateReference[problem.horizon];
        Jn += problem.weights.terminalScale * dx.dot(q.cwiseProduct(dx));
        const double expected = -(alpha * dV1 + alpha * alpha * dV2);
        if (std::isfinite(Jn) && J - Jn >= 1e-6 * expected) accepted = true;
      }
    }
    if (!accepted) {
      // Levenberg-style fallback: a stiffer input Hessian shortens the step.
      regularisation = std::max(1e-6, regularisation * 10.0);
      if (regularisation > 1e8) return done(NmpcSolveStatus::Stalled, J);
      continue;
    }
    regularisation = 0.0;
    u_ = uTrial_;
    J = rollout(problem, x0);
  }
  return done(NmpcSolveStatus::IterationLimit, J);
}

}  // namespace morphplan
