#include "plugins/optimizers/shape_adaptive_optimizer.h"

#include <lbfgs.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "plugins/optimizers/limit_guard.h"
#include "plugins/optimizers/time_map.h"

namespace morphplan {

ShapeAdaptiveOptions ShapeAdaptiveOptions::fromParams(const Params& params) {
  ShapeAdaptiveOptions o;
  o.samplesPerPiece = params.getInt("samples_per_piece", o.samplesPerPiece, 2, 256);
  o.warmStart.pieceLength = params.getPositive("piece_length_m", o.warmStart.pieceLength);
  o.warmStart.minPieces = params.getInt("min_pieces", o.warmStart.minPieces, 1, 1000);
  o.warmStart.maxPieces = params.getInt("max_pieces", o.warmStart.maxPieces, 1, 1000);
  if (o.warmStart.maxPieces < o.warmStart.minPieces)
    throw InputError(params.context() + ".max_pieces", "must be >= min_pieces");
  o.timeWeight = params.getPositive("time_weight", o.timeWeight, true);
  const std::string kind = params.getChoice("penalty", "smoothed_l1", {"smoothed_l1", "cubic"});
  o.penalty = kind == "cubic" ? PenaltyKind::Cubic : PenaltyKind::SmoothedL1;
  o.penaltyEpsilon = params.getPositive("penalty_epsilon", o.penaltyEpsilon);
  o.penaltyEpsilonDynamics = params.getPositive("penalty_epsilon_dynamics", o.penaltyEpsilon);
  o.penaltyEpsilonSafety = params.getPositive("penalty_epsilon_safety", o.penaltyEpsilon);
  PenaltyWeights& w = o.weights;
  w.velocity = params.getPositive("weight_vel", w.velocity, true);
  w.acceleration = params.getPositive("weight_acc", w.acceleration, true);
  w.radiusRate = params.getPositive("weight_radius_rate", w.radiusRate, true);
  w.radiusAcc = params.getPositive("weight_radius_acc", w.radiusAcc, true);
  w.radiusRange = params.getPositive("weight_radius_range", w.radiusRange, true);
  w.safety = params.getPositive("weight_safety", w.safety, true);
  w.bounds = params.getPositive("weight_bounds", w.bounds, true);
  w.sorr = params.getPositive("sorr_weight", w.sorr, true);
  o.penaltyScale = params.getPositive("penalty_scale", o.penaltyScale);
  o.yaw = params.getDouble("yaw", o.yaw);
  o.memory = params.getInt("lbfgs_memory", o.memory, 1, 256);
  o.relCostTolerance = params.getPositive("rel_cost_tolerance", o.relCostTolerance);
  o.past = params.getInt("past", o.past, 1, 100);
  o.maxIterations = params.getInt("max_iterations", o.maxIterations, 0, 1000000);
  o.radiusVariableScale = params.getPositive("radius_variable_scale", o.radiusVariableScale);
  o.timeScaling = params.getBool("initial_time_scaling", o.timeScaling);
  o.limitGuard = params.getBool("limit_guard", o.limitGuard);
  o.limitGuardTolerance = params.getPositive("limit_guard_tolerance", o.limitGuardTolerance, true);
  o.radiusPolishFactor = params.getPositive("radius_polish_factor", o.radiusPolishFactor);
  o.radiusRangeInset = params.getPositive("radius_range_inset_m", o.radiusRangeInset, true);
  if (o.radiusRangeInset >= 0.01)
    throw InputError(params.context() + ".radius_range_inset_m",
                     "must be < 0.01 m (a fraction of the range)");
  const std::string ls =
      params.getChoice("line_search", "backtracking_wolfe",
                       {"more_thuente", "backtracking_wolfe", "backtracking_strong_wolfe", "armijo"});
  o.lineSearch = ls == "more_thuente"                ? LBFGS_LINESEARCH_MORETHUENTE
                 : ls == "backtracking_wolfe"        ? LBFGS_LINESEARCH_BACKTRACKING_WOLFE
                 : ls == "backtracking_strong_wolfe" ? LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE
                                                     : LBFGS_LINESEARCH_BACKTRACKING_ARMIJO;
  return o;
}

ObjectiveWeights ShapeAdaptiveOptimizer::objectiveWeights() const {
  ObjectiveWeights w;
  w.sorrWeight = options_.weights.sorr;
  w.timeWeight = options_.timeWeight;
  w.yaw = options_.yaw;
  return w;
}

TrajectoryOptimizerPtr ShapeAdaptiveOptimizer::withPenaltiesRaised(double factor) const {
  if (!std::isfinite(factor) || factor <= 0.0)
    throw std::invalid_argument("withPenaltiesRaised: factor must be finite and > 0");
  ShapeAdaptiveOptions raised = options_;
  raised.penaltyScale *= factor;
  return std::make_unique<ShapeAdaptiveOptimizer>(std::move(raised));
}

TrajectoryOptimizerPtr ShapeAdaptiveOptimizer::withPins(const std::vector<PathPin>& pins) const {
  ShapeAdaptiveOptions pinned = options_;
  pinned.pins = pins;
  return std::make_unique<ShapeAdaptiveOptimizer>(std::move(pinned));
}

MincoObjective makeObjective(const PlanningProblem& problem, const ShapeAdaptiveOptions& options,
                             const FrontEndResult& frontEnd, Eigen::VectorXd& x0) {
  WarmStartOptions wso = options.warmStart;
  wso.fallbackSpeed = 0.5 * problem.limits.maxVel;
  const bool holdStart = problem.holdsStartState();
  // A held start jerk needs an interior joint (Minco4's C^3 first joint).
  if (holdStart) {
    wso.minPieces = std::max(wso.minPieces, 2);
    wso.maxPieces = std::max(wso.maxPieces, 2);
  }
  std::vector<int> pinned;
  WarmStart ws = makePinnedWarmStart(frontEnd, wso, options.pins, pinned);
  const int pieces = static_cast<int>(ws.durations.size());
  const bool radiusFree = problem.radiusMode == RadiusMode::Adaptive;
  const double lo = problem.lowerRadius(), hi = problem.upperRadius();
  const double rStart = radiusFree ? std::clamp(problem.startRadius, lo, hi) : lo;
  const double rGoal = radiusFree ? std::clamp(problem.goalRadius, lo, hi) : lo;
  for (int i = 0; i + 1 < pieces; ++i)
    ws.waypoints(3, i) = radiusFree ? std::clamp(ws.waypoints(3, i), lo, hi) : lo;

  Minco4::BoundaryState head = Minco4::BoundaryState::Zero(), tail = Minco4::BoundaryState::Zero();
  head.row(0) << problem.startPosition.transpose(), rStart;
  head.row(1).head<3>() = problem.startVelocity.transpose();
  head.row(2).head<3>() = problem.startAcceleration.transpose();
  // The radius acceleration of a stitched start is not part of the problem: held at 0.
  if (radiusFree) head(1, 3) = problem.startRadiusRate;
  tail.row(0) << problem.goalPosition.transpose(), rGoal;
  std::optional<Eigen::RowVector4d> headJerk;
  if (holdStart)
    headJerk = Eigen::RowVector4d(problem.startJerk.x(), problem.startJerk.y(), problem.startJerk.z(), 0.0);

  ObjectiveSettings settings;
  settings.samplesPerPiece = options.samplesPerPiece;
  settings.timeWeight = options.timeWeight;
  settings.pinnedWaypoints = pinned;
  SamplePenalty& pen = settings.penalty;
  pen.kind = options.penalty;
  pen.epsilon = options.penaltyEpsilon;
  pen.epsilonDynamics = options.penaltyEpsilonDynamics;
  pen.epsilonSafety = options.penaltyEpsilonSafety;
  pen.weights = options.weights;
  const double s = options.penaltyScale;
  pen.weights.velocity *= s;
  pen.weights.acceleration *= s;
  pen.weights.radiusRate *= s;
  pen.weights.radiusAcc *= s;
  pen.weights.radiusRange *= s;
  pen.weights.safety *= s;
  pen.weights.bounds *= s;
  pen.maxVel = problem.limits.maxVel;
  pen.maxAcc = problem.limits.maxAcc;
  pen.maxRadiusRate = problem.limits.maxRadiusRate;
  pen.maxRadiusAcc = problem.limits.maxRadiusAcc;
  // The inset keeps the penalty's soft violations inside the true range; the limit guard is the
  // exact gate (limit_guard.h). Capped at a quarter of the range for very narrow ranges.
  const double inset = std::min(options.radiusRangeInset, 0.25 * (hi - lo));
  pen.rMin = lo + inset;
  pen.rMax = hi - inset;
  pen.sorrReference = problem.robot ? problem.robot->maxRadius() : hi;
  pen.radiusFree = radiusFree;
  pen.margin = problem.safetyMargin;
  pen.yaw = options.yaw;
  pen.clearance = problem.collision.clearance.get();
  settings.moving = problem.collision.moving.get();
  settings.startTimeS = problem.startTimeS;
  if (problem.scene) {
    pen.bounds = problem.scene->bounds;
    // Leaving the bounds counts as a collision for the exact checker, so the bounds are an
    // obstacle: the body keeps the safety margin from them too (widened with it on a retry).
    // With the bounding sphere alone as the target, the soft penalty let a tilted body sit on
    // the bounds' face, inside the verifier's sweep tolerance (max_size on Table I seeds 5027,
    // 5264, 5311, 5793, 5946: every retry re-converged there).
    pen.boundsMargin = (pen.clearance ? pen.clearance->boundingRadius(hi) : hi) + problem.safetyMargin;
  }
  MincoObjective objective(settings, head, tail, pieces, headJerk);
  x0 = objective.pack(ws.waypoints, ws.durations);
  return objective;
}

namespace {

struct SolverContext {
  MincoObjective* objective = nullptr;
  std::chrono::steady_clock::time_point start{};
  double budget = 0.0;
  bool timedOut = false;
  int iterations = 0;
  bool nonFinite = false;
  long evaluations = 0;
  /** Diagonal variable scaling: the solver sees y = x / scale. */
  Eigen::VectorXd scale;
  Eigen::VectorXd xBuffer, gBuffer;
};

lbfgsfloatval_t evaluateCallback(void* instance, const lbfgsfloatval_t* x, lbfgsfloatval_t* g,
                                 const int /*n*/, const lbfgsfloatval_t /*step*/) {
  auto* ctx = static_cast<SolverContext*>(instance);
  ++ctx->evaluations;
  const int n = static_cast<int>(ctx->scale.size());
  for (int i = 0; i < n; ++i) ctx->xBuffer(i) = x[i] * ctx->scale(i);
  const double cost = ctx->objective->evaluate(ctx->xBuffer.data(), g ? ctx->gBuffer.data() : nullptr);
  if (g)
    for (int i = 0; i < n; ++i) g[i] = ctx->gBuffer(i) * ctx->scale(i);
  if (!std::isfinite(cost)) ctx->nonFinite = true;
  return cost;
}

int progressCallback(void* instance, const lbfgsfloatval_t*, const lbfgsfloatval_t*, const lbfgsfloatval_t,
                     const lbfgsfloatval_t, const lbfgsfloatval_t, const lbfgsfloatval_t, int, int k, int) {
  auto* ctx = static_cast<SolverContext*>(instance);
  ctx->iterations = k;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx->start).count();
  if (elapsed > ctx->budget) {
    ctx->timedOut = true;
    return 1;
  }
  return 0;
}

lbfgs_parameter_t solverParameters(const ShapeAdaptiveOptions& options) {
  lbfgs_parameter_t param;
  lbfgs_parameter_init(&param);
  param.m = options.memory;
  param.epsilon = 1e-8;
  param.past = options.past;
  param.delta = options.relCostTolerance;
  param.max_iterations = options.maxIterations;
  param.max_linesearch = 64;
  param.linesearch = options.lineSearch;
  return param;
}

// Every exit except bad input leaves x at the last accepted iterate (libLBFGS reverts failed
// line searches); verification decides whether it is good enough.
bool isUsableExit(int ret) {
  return ret >= 0 || ret == LBFGSERR_CANCELED || ret == LBFGSERR_MAXIMUMITERATION ||
         ret == LBFGSERR_ROUNDING_ERROR || ret == LBFGSERR_MINIMUMSTEP || ret == LBFGSERR_MAXIMUMSTEP ||
         ret == LBFGSERR_MAXIMUMLINESEARCH || ret == LBFGSERR_WIDTHTOOSMALL ||
         ret == LBFGSERR_INCORRECT_TMINMAX || ret == LBFGSERR_OUTOFINTERVAL ||
         ret == LBFGSERR_INCREASEGRADIENT;
}

// The run's one-line account: solver exit, work done, the cost and its parts.
void describeRun(std::ostream& msg, int ret, const SolverContext& ctx, const MincoObjective& objective,
                 const ObjectiveBreakdown& breakdown, double cost, const ShapeAdaptiveOptions& options) {
  msg << "lbfgs status " << ret << " after " << ctx.iterations << " iterations (" << ctx.evaluations
      << " evaluations); pieces " << objective.pieceCount() << "; cost " << cost << " (energy "
      << breakdown.positionEnergy + breakdown.radiusEnergy << ", time " << breakdown.timeCost << ", sorr "
      << breakdown.samples.sorr << ", penalties dynamics " << breakdown.samples.dynamics << " radius "
      << breakdown.samples.radius << " safety " << breakdown.samples.safety << " bounds "
      << breakdown.samples.bounds << "); body points read at " << breakdown.samples.bodyQueries << " of "
      << objective.pieceCount() * (options.samplesPerPiece + 1) << " samples";
  if (ret == LBFGS_STOP || ret == LBFGS_SUCCESS || ret == LBFGS_ALREADY_MINIMIZED)
    msg << "; converged (tolerance)";
  else if (ret == LBFGSERR_MAXIMUMITERATION)
    msg << "; stopped at the iteration cap " << options.maxIterations;
}

// The exact-extrema gate (limit_guard.h) on a solved trajectory; its work goes into the message.
PiecewiseTrajectory guardLimits(const PlanningProblem& problem, const ShapeAdaptiveOptions& options,
                                PiecewiseTrajectory trajectory, std::ostream& msg) {
  LimitGuardSettings settings;
  settings.rMin = problem.lowerRadius();
  settings.rMax = problem.upperRadius();
  settings.radiusFree = problem.radiusMode == RadiusMode::Adaptive;
  settings.limits = problem.limits;
  settings.dynamicTolerance = options.limitGuardTolerance;
  settings.holdStart = problem.holdsStartState();
  const LimitGuardReport report = enforceLimits(trajectory, settings);
  if (report.radiusScale != 1.0)
    msg << "; limit guard: radius range [" << report.before.minRadius << ", " << report.before.maxRadius
        << "] m mapped into [" << report.after.minRadius << ", " << report.after.maxRadius << "] m";
  if (report.timeDilation != 1.0) msg << "; limit guard: time dilated by " << report.timeDilation;
  if (!report.note.empty()) msg << "; limit guard: " << report.note;
  return trajectory;
}

// Whether the radius of x leaves its range by more than the guard's map should repair: the
// excess or a boundary radius shift beyond LimitGuardSettings::maxBoundaryRadiusShift (1 mm).
bool radiusNeedsPolish(const PlanningProblem& problem, MincoObjective& objective, const double* x) {
  if (problem.radiusMode != RadiusMode::Adaptive) return false;
  LimitGuardSettings settings;
  settings.rMin = problem.lowerRadius();
  settings.rMax = problem.upperRadius();
  return radiusMapReach(objective.trajectory(x), settings) > settings.maxBoundaryRadiusShift;
}

// L-BFGS on `objective` from x (unscaled, overwritten with the result); the libLBFGS status.
int runSolver(MincoObjective& objective, double* x, const PlanningProblem& problem,
              const ShapeAdaptiveOptions& options, SolverContext& ctx) {
  const int n = objective.dimension();
  lbfgs_parameter_t param = solverParameters(options);
  ctx.objective = &objective;
  ctx.scale = Eigen::VectorXd::Ones(n);
  // Diagonal scaling of the radius variables (the solver sees r / scale): their range
  // (0.08 m) and curvature differ from the positions' by orders of magnitude.
  if (problem.radiusMode == RadiusMode::Adaptive && objective.pieceCount() > 1)
    ctx.scale.tail(objective.pieceCount() - 1).setConstant(options.radiusVariableScale);
  ctx.xBuffer.resize(n);
  ctx.gBuffer.resize(n);
  for (int i = 0; i < n; ++i) x[i] /= ctx.scale(i);
  lbfgsfloatval_t fx = 0.0;
  const int ret = lbfgs(n, x, &fx, evaluateCallback, progressCallback, &ctx, &param);
  for (int i = 0; i < n; ++i) x[i] *= ctx.scale(i);
  return ret;
}

}  // namespace

void scaleTimes(MincoObjective& objective, Eigen::VectorXd& x) {
  // The uniform time scale is the slowest direction for L-BFGS (energy ~ s^-5 against time ~ s),
  // so it is settled first by a 1-D search with the waypoints held.
  const int m = objective.pieceCount();
  Eigen::VectorXd durations(m);
  for (int i = 0; i < m; ++i) durations(i) = durationFromTau(x(i));
  Eigen::VectorXd trial = x;
  auto costAt = [&](double logScale) {
    const double s = std::exp(logScale);
    for (int i = 0; i < m; ++i) trial(i) = tauFromDuration(s * durations(i));
    return objective.evaluate(trial.data(), nullptr);
  };
  const double lo = std::log(0.25), hi = std::log(4.0);
  const int grid = 13;
  double best = 0.0, bestCost = costAt(0.0);
  for (int k = 0; k < grid; ++k) {
    const double u = lo + (hi - lo) * k / (grid - 1);
    const double c = costAt(u);
    if (c < bestCost) {
      bestCost = c;
      best = u;
    }
  }
  const double h = (hi - lo) / (grid - 1);
  double a = best - h, b = best + h;
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double c1 = b - phi * (b - a), c2 = a + phi * (b - a);
  double f1 = costAt(c1), f2 = costAt(c2);
  for (int it = 0; it < 12; ++it) {
    if (f1 < f2) {
      b = c2;
      c2 = c1;
      f2 = f1;
      c1 = b - phi * (b - a);
      f1 = costAt(c1);
    } else {
      a = c1;
      c1 = c2;
      f1 = f2;
      c2 = a + phi * (b - a);
      f2 = costAt(c2);
    }
  }
  const double u = f1 < f2 ? c1 : c2;
  if (std::min(f1, f2) < bestCost) best = u;
  const double s = std::exp(best);
  for (int i = 0; i < m; ++i) x(i) = tauFromDuration(s * durations(i));
}

OptimizerResult ShapeAdaptiveOptimizer::optimize(const PlanningProblem& problem,
                                                 const FrontEndResult& warmStart) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimizerResult result;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  if (!warmStart.success() || warmStart.waypoints.size() < 2) {
    result.status = PlanStatus::OptimizerFailed;
    result.message = "no front-end path to warm-start from";
    result.wallTimeS = elapsed();
    return result;
  }
  Eigen::VectorXd x0;
  MincoObjective objective = makeObjective(problem, options_, warmStart, x0);
  const int n = objective.dimension();

  if (options_.timeScaling) scaleTimes(objective, x0);

  lbfgsfloatval_t* x = lbfgs_malloc(n);
  if (!x) {
    result.message = "out of memory";
    return result;
  }
  SolverContext ctx;
  ctx.start = t0;
  ctx.budget = problem.timeBudgetS;
  for (int i = 0; i < n; ++i) x[i] = x0(i);
  const int ret = runSolver(objective, x, problem, options_, ctx);
  bool usable = isUsableExit(ret);
  std::ostringstream polishMsg;
  // The soft safety term can push the radius far outside its range (rim points moving away from
  // an obstacle over or under the ring), and raising every weight keeps that balance. The
  // polish re-solves from the solution with only the radius-range weight raised, so the whole
  // trajectory (positions too) makes room for a radius inside its range.
  if (usable && !ctx.timedOut && options_.limitGuard && options_.radiusPolishFactor > 1.0 &&
      radiusNeedsPolish(problem, objective, x)) {
    ShapeAdaptiveOptions polish = options_;
    polish.weights.radiusRange *= options_.radiusPolishFactor;
    Eigen::VectorXd unused;
    MincoObjective stiff = makeObjective(problem, polish, warmStart, unused);
    const int before = ctx.iterations;
    const int polishRet = runSolver(stiff, x, problem, polish, ctx);
    usable = isUsableExit(polishRet);
    polishMsg << "; radius polish (radius-range weight x" << options_.radiusPolishFactor << "): lbfgs status "
              << polishRet << " after " << ctx.iterations << " iterations";
    ctx.iterations += before;
  }
  ObjectiveBreakdown breakdown;
  const double cost = objective.evaluate(x, nullptr, &breakdown);
  std::ostringstream msg;
  describeRun(msg, ret, ctx, objective, breakdown, cost, options_);
  msg << polishMsg.str();
  result.iterations = ctx.iterations;
  result.cost = cost;
  if (!usable || !std::isfinite(cost) || ctx.nonFinite) {
    result.status = PlanStatus::OptimizerFailed;
    msg << "; " << (std::isfinite(cost) ? "solver error" : "non-finite cost");
  } else if (ctx.timedOut) {
    // The wall-clock budget is a safety cap only: normal runs stop on the tolerances or the
    // iteration cap, which makes the result a function of the input alone. An iterate cut off
    // by the clock depends on the machine's speed, so it is reported as a timeout, never as a
    // success (the trajectory is kept for diagnostics).
    result.status = PlanStatus::Timeout;
    result.trajectory = objective.trajectory(x);
    msg << "; stopped at the wall-clock budget " << problem.timeBudgetS
        << " s before the tolerances or the iteration cap (safety cap; not reached on normal inputs)";
  } else {
    result.trajectory = options_.limitGuard ? guardLimits(problem, options_, objective.trajectory(x), msg)
                                            : objective.trajectory(x);
    result.status = PlanStatus::Success;
  }
  lbfgs_free(x);
  result.message = msg.str();
  result.wallTimeS = elapsed();
  return result;
}

}  // namespace morphplan
