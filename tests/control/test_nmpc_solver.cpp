// The NMPC model's RK4 Jacobians, the stage box QP and the box-DDP solver, checked against
// finite differences, enumeration and Ipopt solving the same discretised problem.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "plugins/controllers/nmpc_solver.h"

using namespace morphplan;

namespace {

NmpcModel testModel() {
  NmpcModel m;
  m.mass = 1.6;
  m.inertia = Eigen::Vector3d(0.012, 0.013, 0.021).asDiagonal();
  m.inertia(0, 1) = m.inertia(1, 0) = 0.0005;
  m.update();
  return m;
}

NmpcProblem climbProblem() {
  NmpcProblem pr;
  pr.horizon = 20;
  pr.stepSeconds = 0.05;
  pr.model = testModel();
  pr.inputMin << 0.6, -0.5, -0.5, -0.1;
  pr.inputMax << 32.0, 0.5, 0.5, 0.1;
  NmpcState xr = NmpcState::Zero();
  xr.segment<3>(0) = Eigen::Vector3d(0.6, -0.3, 2.0);  // far above: thrust saturates early on
  xr(6) = 1.0;
  pr.stateReference.assign(pr.horizon + 1, xr);
  NmpcInput ur(1.6 * 9.81, 0, 0, 0);
  pr.inputReference.assign(pr.horizon, ur);
  return pr;
}

/** The same discretised OCP for Ipopt in multiple-shooting form: z = [u_0, x_1, u_1, x_2, ...]. */
class OcpNlp : public Ipopt::TNLP {
 public:
  OcpNlp(const NmpcProblem& pr, const NmpcState& x0, const std::vector<NmpcInput>& u0)
      : pr_(pr), x0_(x0), u0_(u0) {}
  static constexpr int kBlock = kNmpcInputs + kNmpcStates;
  int n() const { return pr_.horizon * kBlock; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz, Ipopt::Index& nnzh,
                    IndexStyleEnum& style) override {
    n = this->n();
    m = pr_.horizon * kNmpcStates;
    nnz = pr_.horizon * (kNmpcStates * kNmpcInputs + kNmpcStates) +
          (pr_.horizon - 1) * kNmpcStates * kNmpcStates;
    nnzh = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    for (int k = 0; k < n; ++k) {
      xl[k] = -1e19;
      xu[k] = 1e19;
    }
    for (int i = 0; i < pr_.horizon; ++i) {
      for (int j = 0; j < kNmpcInputs; ++j) {
        xl[i * kBlock + j] = pr_.inputMin(j);
        xu[i * kBlock + j] = pr_.inputMax(j);
      }
    }
    for (int k = 0; k < m; ++k) gl[k] = gu[k] = 0.0;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* z, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    NmpcState x = x0_;
    for (int i = 0; i < pr_.horizon; ++i) {
      x = pr_.model.step(x, u0_[i], pr_.stepSeconds);
      for (int j = 0; j < kNmpcInputs; ++j) z[i * kBlock + j] = u0_[i](j);
      for (int j = 0; j < kNmpcStates; ++j) z[i * kBlock + kNmpcInputs + j] = x(j);
    }
    return true;
  }
  NmpcInput u(const Ipopt::Number* z, int i) const { return Eigen::Map<const NmpcInput>(z + i * kBlock); }
  NmpcState x(const Ipopt::Number* z, int i) const {
    return i == 0 ? x0_ : NmpcState(Eigen::Map<const NmpcState>(z + (i - 1) * kBlock + kNmpcInputs));
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number& f) override {
    const NmpcState q = pr_.weights.stateDiagonal();
    f = 0.0;
    for (int i = 0; i < pr_.horizon; ++i) {
      const NmpcState dx = x(z, i) - pr_.stateReference[i];
      const NmpcInput du = u(z, i) - pr_.inputReference[i];
      f += dx.dot(q.cwiseProduct(dx)) + du.dot(pr_.weights.input.cwiseProduct(du));
    }
    const NmpcState dx = x(z, pr_.horizon) - pr_.stateReference[pr_.horizon];
    f += pr_.weights.terminalScale * dx.dot(q.cwiseProduct(dx));
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* z, bool, Ipopt::Number* g) override {
    const NmpcState q = pr_.weights.stateDiagonal();
    for (int k = 0; k < n; ++k) g[k] = 0.0;
    for (int i = 0; i < pr_.horizon; ++i) {
      const NmpcInput du = u(z, i) - pr_.inputReference[i];
      Eigen::Map<NmpcInput>(g + i * kBlock) = 2.0 * pr_.weights.input.cwiseProduct(du);
      const NmpcState dx = x(z, i + 1) - pr_.stateReference[i + 1];
      const double s = (i + 1 == pr_.horizon) ? pr_.weights.terminalScale : 1.0;
      Eigen::Map<NmpcState>(g + i * kBlock + kNmpcInputs) = 2.0 * s * q.cwiseProduct(dx);
    }
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index, Ipopt::Number* g) override {
    for (int i = 0; i < pr_.horizon; ++i) {
      Eigen::Map<NmpcState>(g + i * kNmpcStates) =
          x(z, i + 1) - pr_.model.step(x(z, i), u(z, i), pr_.stepSeconds);
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* row,
                  Ipopt::Index* col, Ipopt::Number* val) override {
    int c = 0;
    for (int i = 0; i < pr_.horizon; ++i) {
      NmpcStateMatrix A;
      NmpcInputMatrix B;
      if (val) pr_.model.stepWithJacobians(x(z, i), u(z, i), pr_.stepSeconds, A, B);
      for (int r = 0; r < kNmpcStates; ++r) {
        for (int j = 0; j < kNmpcInputs; ++j, ++c) {
          if (val)
            val[c] = -B(r, j);
          else
            row[c] = i * kNmpcStates + r, col[c] = i * kBlock + j;
        }
        if (val)
          val[c] = 1.0;
        else
          row[c] = i * kNmpcStates + r, col[c] = i * kBlock + kNmpcInputs + r;
        ++c;
        if (i > 0) {
          for (int j = 0; j < kNmpcStates; ++j, ++c) {
            if (val)
              val[c] = -A(r, j);
            else
              row[c] = i * kNmpcStates + r, col[c] = (i - 1) * kBlock + kNmpcInputs + j;
          }
        }
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* z, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution.assign(z, z + n);
    objective = obj;
  }
  std::vector<double> solution;
  double objective = 0.0;

 private:
  NmpcProblem pr_;
  NmpcState x0_;
  std::vector<NmpcInput> u0_;
};

NmpcState hoverState() {
  NmpcState x = NmpcState::Zero();
  x(6) = 1.0;
  return x;
}

}  // namespace

TEST(NmpcModel, Rk4JacobiansMatchFiniteDifferences) {
  const NmpcModel m = testModel();
  NmpcState x;
  x << 0.1, -0.2, 0.3, 0.5, -0.4, 0.2, 0.9, 0.1, -0.2, 0.3, 0.8, -0.5, 0.4;
  NmpcInput u(17.0, 0.05, -0.03, 0.01);
  NmpcStateMatrix A;
  NmpcInputMatrix B;
  const NmpcState x1 = m.stepWithJacobians(x, u, 0.05, A, B);
  EXPECT_LT((x1 - m.step(x, u, 0.05)).norm(), 1e-14);
  const double h = 1e-6;
  for (int j = 0; j < kNmpcStates; ++j) {
    NmpcState e = NmpcState::Zero();
    e(j) = h;
    const NmpcState fd = (m.step(x + e, u, 0.05) - m.step(x - e, u, 0.05)) / (2 * h);
    EXPECT_LT((fd - A.col(j)).norm(), 1e-7) << "state column " << j;
  }
  for (int j = 0; j < kNmpcInputs; ++j) {
    NmpcInput e = NmpcInput::Zero();
    e(j) = h;
    const NmpcState fd = (m.step(x, u + e, 0.05) - m.step(x, u - e, 0.05)) / (2 * h);
    EXPECT_LT((fd - B.col(j)).norm(), 1e-7) << "input column " << j;
  }
}

TEST(NmpcSolver, BoxQpMatchesActiveSetEnumeration) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix4d M;
    for (int i = 0; i < 16; ++i) M(i) = n01(rng);
    const Eigen::Matrix4d H = M * M.transpose() + 0.1 * Eigen::Matrix4d::Identity();
    Eigen::Vector4d g, lo, hi;
    for (int i = 0; i < 4; ++i) {
      g(i) = 3.0 * n01(rng);
      lo(i) = -std::abs(n01(rng));
      hi(i) = std::abs(n01(rng));
    }
    Eigen::Vector4d x = Eigen::Vector4d::Zero();
    Eigen::Matrix<bool, 4, 1> free;
    ASSERT_TRUE(solveBoxQp(H, g, lo, hi, x, free));
    // Enumerate every assignment of (free, at lower, at upper) and keep the best feasible one.
    double best = 1e300;
    for (int code = 0; code < 81; ++code) {
      int c = code;
      Eigen::Vector4d y = Eigen::Vector4d::Zero();
      std::vector<int> f;
      for (int i = 0; i < 4; ++i, c /= 3) {
        if (c % 3 == 0)
          f.push_back(i);
        else
          y(i) = (c % 3 == 1) ? lo(i) : hi(i);
      }
      if (!f.empty()) {
        Eigen::MatrixXd Hf(f.size(), f.size());
        Eigen::VectorXd rhs(f.size());
        for (std::size_t a = 0; a < f.size(); ++a) {
          rhs(a) = -g(f[a]);
          for (int i = 0; i < 4; ++i) {
            if (std::find(f.begin(), f.end(), i) == f.end()) rhs(a) -= H(f[a], i) * y(i);
          }
          for (std::size_t b = 0; b < f.size(); ++b) Hf(a, b) = H(f[a], f[b]);
        }
        const Eigen::VectorXd yf = Hf.llt().solve(rhs);
        for (std::size_t a = 0; a < f.size(); ++a) y(f[a]) = yf(a);
      }
      if ((y.array() < lo.array() - 1e-12).any() || (y.array() > hi.array() + 1e-12).any()) continue;
      best = std::min(best, 0.5 * y.dot(H * y) + g.dot(y));
    }
    EXPECT_NEAR(0.5 * x.dot(H * x) + g.dot(x), best, 1e-9 * (1 + std::abs(best))) << "trial " << trial;
  }
}

TEST(NmpcSolver, MatchesIpoptWithSaturatedThrust) {
  const NmpcProblem pr = climbProblem();
  const NmpcState x0 = hoverState();
  NmpcSolver solver;
  solver.initialize(pr, x0);
  const NmpcSolveStats stats = solver.solve(pr, x0, 500, 1e-12);
  EXPECT_TRUE(stats.converged);

  Ipopt::SmartPtr<OcpNlp> nlp = new OcpNlp(pr, x0, pr.inputReference);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", 1e-9);
  app->Options()->SetIntegerValue("max_iter", 3000);
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  ASSERT_TRUE(status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) << status;

  if (std::getenv("MORPHPLAN_VERBOSE"))
    std::printf("box-DDP cost %.10g (%d iterations), Ipopt %.10g; u0 F %.6g vs %.6g\n", stats.cost,
                stats.iterations, nlp->objective, solver.inputs()[0](0), nlp->solution[0]);
  EXPECT_NEAR(stats.cost, nlp->objective, 1e-3 * std::abs(nlp->objective));
  EXPECT_NEAR(pr.cost(x0, solver.inputs()), stats.cost, 1e-9 * stats.cost);
  const NmpcInput uIpopt = Eigen::Map<const NmpcInput>(nlp->solution.data());
  const NmpcInput u0 = solver.inputs()[0];
  for (int j = 0; j < kNmpcInputs; ++j) {
    EXPECT_NEAR(u0(j), uIpopt(j), 1e-3 * (pr.inputMax(j) - pr.inputMin(j))) << "input " << j;
  }
  // The reference saturates the thrust: the first input sits on its upper bound in both.
  EXPECT_NEAR(u0(0), pr.inputMax(0), 1e-9);
  EXPECT_NEAR(uIpopt(0), pr.inputMax(0), 1e-4);
}

TEST(NmpcSolver, RealTimeIterationsApproachTheConvergedSolution) {
  const NmpcProblem pr = climbProblem();
  const NmpcState x0 = hoverState();
  NmpcSolver exact;
  exact.initialize(pr, x0);
  const double best = exact.solve(pr, x0, 500, 1e-12).cost;
  NmpcSolver rti;
  rti.initialize(pr, x0);
  const double first = pr.cost(x0, rti.inputs());
  double last = first;
  for (int k = 0; k < 8; ++k) {
    const double c = rti.solve(pr, x0, 1, 0.0).cost;
    EXPECT_LE(c, last + 1e-9);
    last = c;
  }
  EXPECT_LT(last - best, 0.05 * (first - best));
}
