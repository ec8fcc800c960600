#pragma once
// `minco_shape_adaptive`: the paper's back-end (Sec. IV-B). MINCO in [p; r] warm-started from
// any front-end, the objective of minco_objective.h, solved by L-BFGS (libLBFGS) within the
// problem's time budget. Radius optimised (adaptive) or held (max_size, min_size, fixed).
#include <string>
#include <vector>

#include "core/params.h"
#include "plugins/api/optimizer.h"
#include "plugins/optimizers/minco_objective.h"
#include "plugins/optimizers/warm_start.h"

namespace morphplan {

/** Parameters of the optimizer (YAML keys in brackets). */
struct ShapeAdaptiveOptions {
  /** [samples_per_piece] K. */
  int samplesPerPiece = 16;
  /** [piece_length_m], [min_pieces], [max_pieces] for the warm start. */
  WarmStartOptions warmStart;
  /** [time_weight] w_T, [sorr_weight] a. */
  double timeWeight = 1.0;
  /** [penalty] "smoothed_l1" | "cubic", [penalty_epsilon]. */
  PenaltyKind penalty = PenaltyKind::SmoothedL1;
  double penaltyEpsilon = 1e-2;
  /** [penalty_epsilon_dynamics] smoothing width of the speed and acceleration terms (their
   *  violations are in m^2/s^2 and m^2/s^4); defaults to penalty_epsilon. */
  double penaltyEpsilonDynamics = 1e-2;
  /** [penalty_epsilon_safety] smoothing width of the full-shape safety term, m; defaults to
   *  penalty_epsilon. A width near the margin keeps the barrier soft enough for L-BFGS to
   *  settle in a few hundred iterations; the exact FCL check still decides success. */
  double penaltyEpsilonSafety = 1e-2;
  /** [weight_vel], [weight_acc], [weight_radius_rate], [weight_radius_acc], [weight_radius_range],
   *  [weight_safety], [weight_bounds], [sorr_weight]. */
  PenaltyWeights weights;
  /** [penalty_scale]: multiplies every constraint weight (a retry raises it through
   *  withPenaltiesRaised). */
  double penaltyScale = 1.0;
  /** [yaw] heading of the attitude R(a), rad. */
  double yaw = 0.0;
  /** [lbfgs_memory], [rel_cost_tolerance] over [past] iterations, [max_iterations] (0:
   *  unlimited). The tolerance and the iteration cap end every normal run, so the result is a
   *  function of the input alone; the wall-clock budget (problem.timeBudgetS) is a safety cap
   *  whose hit is reported as PlanStatus::Timeout. */
  int memory = 64;
  double relCostTolerance = 1e-5;
  int past = 3;
  int maxIterations = 2000;
  /** [radius_variable_scale]: the solver's radius variables are r / scale (diagonal
   *  preconditioning of L-BFGS; the objective and its optimum are unchanged). */
  double radiusVariableScale = 0.1;
  /** [line_search] "more_thuente" | "backtracking_wolfe" | "backtracking_strong_wolfe" | "armijo". */
  int lineSearch = 2;
  /** [initial_time_scaling]: 1-D search of a uniform time scale of the warm start first. */
  bool timeScaling = false;
  /** [limit_guard]: after the solver, the exact-extrema gate of limit_guard.h moves the
   *  trajectory inside every limit the verifier checks (radius range, v, a, r', r''). */
  bool limitGuard = true;
  /** [limit_guard_tolerance]: the guard holds the dynamic limits to L (1 + tolerance); 0.05 is
   *  the verifier's own tolerance (VerificationOptions::dynamicTolerance). */
  double limitGuardTolerance = 0.05;
  /** [radius_polish_factor]: when the solved radius leaves its range (exact extrema), L-BFGS is
   *  run again from the solution with weight_radius_range times this (> 0; <= 1 disables). */
  double radiusPolishFactor = 100.0;
  /** [radius_range_inset_m]: the radius-range penalty aims at [r_min + inset, r_max - inset],
   *  so that the soft penalty's small violations stay inside the true range (m, >= 0). */
  double radiusRangeInset = 5e-4;
  /** Points the trajectory must pass through (set by withPins, not a YAML key). */
  std::vector<PathPin> pins;

  /** Reads and validates every key once (unknown ones are rejected by the registry's
   *  Params::finish). */
  static ShapeAdaptiveOptions fromParams(const Params& params);
};

/** Builds the objective for a problem and warm start; fills x0. Exposed for tests/benchmarks. */
MincoObjective makeObjective(const PlanningProblem& problem, const ShapeAdaptiveOptions& options,
                             const FrontEndResult& warmStart, Eigen::VectorXd& x0);

/** Rescales the durations in x uniformly to the best objective value (waypoints held). */
void scaleTimes(MincoObjective& objective, Eigen::VectorXd& x);

/** The optimizer plugin. */
class ShapeAdaptiveOptimizer : public TrajectoryOptimizer {
 public:
  explicit ShapeAdaptiveOptimizer(ShapeAdaptiveOptions options) : options_(std::move(options)) {}
  OptimizerResult optimize(const PlanningProblem& problem, const FrontEndResult& warmStart) override;
  /** sorr_weight, time_weight and yaw of the options. */
  ObjectiveWeights objectiveWeights() const override;
  /** The same options with penalty_scale multiplied by `factor`. */
  TrajectoryOptimizerPtr withPenaltiesRaised(double factor) const override;
  /** The same options with `pins` as hard waypoints (makePinnedWarmStart, pinned in the
   *  objective). */
  TrajectoryOptimizerPtr withPins(const std::vector<PathPin>& pins) const override;
  /** Options in use. */
  const ShapeAdaptiveOptions& options() const { return options_; }

 private:
  ShapeAdaptiveOptions options_;
};

}  // namespace morphplan
