#pragma once
// Real-time solver for the tracking NMPC: box-constrained DDP (Gauss-Newton / iLQR flavour).
// The backward pass is a Riccati recursion over the stages in which each stage solves a small
// box-constrained QP in the input (projected Newton), so the feedback gains act only on the
// inputs that are not at a bound; the forward pass rolls out the RK4 model with a line search.
// Run to convergence (iterate) or one iteration per control step warm-started by a shift (RTI).
#include <vector>

#include "plugins/controllers/nmpc_model.h"

namespace morphplan {

/** Diagonal weights of the quadratic cost of paper Eq. 14. */
struct NmpcWeights {
  Eigen::Vector3d position = Eigen::Vector3d::Constant(200.0);
  Eigen::Vector3d velocity = Eigen::Vector3d::Constant(1.0);
  Eigen::Vector4d attitude = Eigen::Vector4d::Constant(100.0);
  Eigen::Vector3d rates = Eigen::Vector3d::Constant(1.0);
  NmpcInput input = NmpcInput::Constant(1.0);
  /** Terminal weight Q_N = terminalScale * Q. */
  double terminalScale = 1.0;
  /** The stage state weight diag(Q). */
  NmpcState stateDiagonal() const;
};

/** One discretised tracking problem: sum_i |x_i - xr_i|_Q^2 + |u_i - ur_i|_R^2 + |x_N - xr_N|_QN^2,
 *  x_{i+1} = RK4(x_i, u_i), x_0 given, uMin <= u_i <= uMax. */
struct NmpcProblem {
  int horizon = 20;
  double stepSeconds = 0.05;
  NmpcModel model;
  NmpcWeights weights;
  NmpcInput inputMin = NmpcInput::Constant(-1e9);
  NmpcInput inputMax = NmpcInput::Constant(1e9);
  /** Reference states, horizon + 1 of them. */
  std::vector<NmpcState> stateReference;
  /** Reference inputs, horizon of them. */
  std::vector<NmpcInput> inputReference;

  /** Cost of an input sequence from x0 (rolled out). */
  double cost(const NmpcState& x0, const std::vector<NmpcInput>& inputs) const;
};

/** How one call to the solver ended. */
enum class NmpcSolveStatus {
  /** The predicted decrease fell under the tolerance. */
  Converged,
  /** maxIterations ran (the normal end of a real-time iteration). */
  IterationLimit,
  /** The wall-clock budget ran out first; the nominal is the last accepted iterate, i.e. the
   *  warm start (the previous solution shifted, or the clamped reference inputs at a cold start)
   *  when no iteration completed in time. */
  Timeout,
  /** No step was accepted even with the strongest regularisation. */
  Stalled,
};

/** "converged", "iteration_limit", "timeout" or "stalled". */
const char* toString(NmpcSolveStatus status);

/** What one call to the solver did. */
struct NmpcSolveStats {
  int iterations = 0;
  double cost = 0.0;
  /** Predicted cost decrease of the last iteration (a convergence measure). */
  double expectedDecrease = 0.0;
  bool converged = false;
  NmpcSolveStatus status = NmpcSolveStatus::IterationLimit;
  /** Wall-clock time of the call, s. */
  double wallTimeS = 0.0;
};

/** Box-DDP solver with warm start. Not thread-safe; one per controller. */
class NmpcSolver {
 public:
  /** Sets the nominal inputs to the (clamped) reference inputs and rolls out from x0. */
  void initialize(const NmpcProblem& problem, const NmpcState& x0);
  /** Runs up to maxIterations DDP iterations from the current nominal, stopping when the predicted
   *  decrease falls under tolerance * (1 + cost), or when `timeBudgetS` (> 0; 0 = no clock limit)
   *  of wall-clock time has passed since the call began: the clock is read before every backward
   *  pass and every line-search trial, so the call overruns the budget by at most one of those.
   *  A step whose line search was cut off is not taken (status Timeout). */
  NmpcSolveStats solve(const NmpcProblem& problem, const NmpcState& x0, int maxIterations, double tolerance,
                       double timeBudgetS = 0.0);
  /** Moves the nominal inputs forward by `stages` (may be fractional: linear interpolation);
   *  the tail repeats the last input. */
  void shift(double stages);
  /** True once initialize() has run for this horizon length. */
  bool initialized(int horizon) const { return static_cast<int>(u_.size()) == horizon; }
  /** Nominal inputs (horizon of them). */
  const std::vector<NmpcInput>& inputs() const { return u_; }
  /** Nominal states (horizon + 1 of them). */
  const std::vector<NmpcState>& states() const { return x_; }

 private:
  double rollout(const NmpcProblem& problem, const NmpcState& x0);
  bool backwardPass(const NmpcProblem& problem, double regularisation, double& dV1, double& dV2);
  std::vector<NmpcInput> u_;
  std::vector<NmpcState> x_;
  std::vector<NmpcStateMatrix> A_;
  std::vector<NmpcInputMatrix> B_;
  std::vector<NmpcInput> k_;
  std::vector<Eigen::Matrix<double, kNmpcInputs, kNmpcStates>> K_;
  std::vector<NmpcInput> uTrial_;
  std::vector<NmpcState> xTrial_;
};

/** Minimises 0.5 x'Hx + g'x over lo <= x <= hi (H positive definite, 4 x 4) by projected Newton
 *  from x (in/out). Returns the free-set mask (true = not at a bound) or false on a factorisation failure. */
bool solveBoxQp(const Eigen::Matrix4d& H, const Eigen::Vector4d& g, const Eigen::Vector4d& lo,
                const Eigen::Vector4d& hi, Eigen::Vector4d& x, Eigen::Matrix<bool, 4, 1>& free);

}  // namespace morphplan
