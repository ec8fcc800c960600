// MINCO and optimizer objective costs: parameter setting (banded solve), energy + gradient chain,
// the whole objective with and without the full-shape safety term, per piece count M; and one
// optimizer run on the default narrow-gap scene.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/planning_query.h"
#include "pipeline/trajectory_verifier.h"
#include "plugins/optimizers/minco.h"
#include "plugins/optimizers/shape_adaptive_optimizer.h"

namespace {

using namespace morphplan;

struct MincoCase {
  Minco4 minco;
  Eigen::Matrix4Xd q;
  Eigen::VectorXd T;
  explicit MincoCase(int M) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Minco4::BoundaryState head = Minco4::BoundaryState::Zero(), tail = Minco4::BoundaryState::Zero();
    tail(0, 0) = M;
    minco.setConditions(head, tail, M);
    q.resize(4, M - 1);
    for (int i = 0; i < M - 1; ++i) q.col(i) << i + 1 + 0.2 * u(rng), u(rng), u(rng), 0.17 + 0.02 * u(rng);
    T = Eigen::VectorXd::Constant(M, 0.8);
  }
};

void BM_MincoSetParameters(benchmark::State& state) {
  MincoCase c(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    c.minco.setParameters(c.q, c.T);
    benchmark::DoNotOptimize(c.minco.coefficients().data());
  }
  state.counters["ns_per_piece"] =
      benchmark::Counter(static_cast<double>(state.range(0)),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MincoSetParameters)->Arg(10)->Arg(20)->Arg(40)->Arg(80);

void BM_MincoEnergyGradient(benchmark::State& state) {
  const int M = static_cast<int>(state.range(0));
  MincoCase c(M);
  c.minco.setParameters(c.q, c.T);
  MincoCoefficients gc(6 * M, 4);
  Eigen::VectorXd gt(M), gT;
  Eigen::Matrix4Xd gq;
  const Eigen::Vector4d w = Eigen::Vector4d::Ones();
  for (auto _ : state) {
    gc.setZero();
    gt.setZero();
    benchmark::DoNotOptimize(w.dot(c.minco.addEnergyWithGradients(w, gc, gt)));
    c.minco.propagateGradient(gc, gt, gq, gT);
    benchmark::DoNotOptimize(gT.data());
  }
  state.counters["ns_per_piece"] = benchmark::Counter(
      static_cast<double>(M), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MincoEnergyGradient)->Arg(10)->Arg(20)->Arg(40)->Arg(80);

struct SceneCase {
  PlanningProblem problem;
  SceneCase() {
    static ScenePtr scene = std::make_shared<Scene>(generateScene("narrow_gaps", 1));
    PipelineConfig cfg;
    cfg.path = "bench";
    problem = makePlanningProblem(scene, RobotModel::loadDefault(), cfg);
  }
  static SceneCase& get() {
    static SceneCase c;
    return c;
  }
};

// Whole objective + gradient on a straight warm start through the walls (safety active where
// the line meets a wall), M pieces, K = 16.
void objectiveBench(benchmark::State& state, bool safety) {
  const int M = static_cast<int>(state.range(0));
  PlanningProblem problem = SceneCase::get().problem;
  if (!safety) problem.collision.clearance.reset();
  FrontEndResult fe;
  fe.status = PlanStatus::Success;
  for (int i = 0; i <= 4; ++i) {
    Waypoint w;
    w.t = 8.0 * i;  // 1.25 m/s mean: dynamic limits mostly inactive, as near convergence
    w.p = problem.startPosition + (problem.goalPosition - problem.startPosition) * (i / 4.0);
    w.r = 0.17;
    fe.waypoints.push_back(w);
  }
  ShapeAdaptiveOptions options;
  options.warmStart.minPieces = options.warmStart.maxPieces = M;
  Eigen::VectorXd x;
  MincoObjective objective = makeObjective(problem, options, fe, x);
  Eigen::VectorXd g(objective.dimension());
  for (auto _ : state) benchmark::DoNotOptimize(objective.evaluate(x.data(), g.data()));
  ObjectiveBreakdown b;
  objective.evaluate(x.data(), nullptr, &b);
  const double samples = M * (options.samplesPerPiece + 1.0);
  state.counters["ns_per_sample"] = benchmark::Counter(
      samples, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["body_query_share"] = b.samples.bodyQueries / samples;
}
void BM_ObjectiveNoSafety(benchmark::State& state) {
  objectiveBench(state, false);
}
void BM_ObjectiveWithSafety(benchmark::State& state) {
  objectiveBench(state, true);
}
BENCHMARK(BM_ObjectiveNoSafety)->Arg(10)->Arg(20)->Arg(40)->Arg(80);
BENCHMARK(BM_ObjectiveWithSafety)->Arg(10)->Arg(20)->Arg(40)->Arg(80);

// The default scene's front-end path (narrow_gaps seed 1, kinodynamic A*; RRT-Connect if
// the A* finds none), computed once.
const FrontEndResult& defaultScenePath() {
  static FrontEndResult fe = [] {
    PlanningProblem problem = SceneCase::get().problem;
    PluginRegistry registry = makeBuiltinRegistry();
    for (const char* type : {"kinodynamic_astar", "ompl_rrtconnect"}) {
      auto frontEnd = registry.makeFrontEnd(type, Params());
      PlanningProblem p = problem;
      p.timeBudgetS = 2.0;
      FrontEndResult r = frontEnd->plan(p);
      if (r.success()) return r;
    }
    return FrontEndResult{};
  }();
  return fe;
}

ShapeAdaptiveOptions shippedOptions() {
  const PipelineConfig cfg =
      loadPipeline(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/shape_adaptive.yaml");
  return ShapeAdaptiveOptions::fromParams(Params(cfg.optimizer.params, "shape_adaptive.yaml"));
}

// The settings shipped before the speed work (for the before/after ratio in one run).
ShapeAdaptiveOptions previousOptions() {
  ShapeAdaptiveOptions o = shippedOptions();
  o.memory = 32;
  o.maxIterations = 0;
  o.radiusVariableScale = 1.0;
  o.penaltyEpsilonDynamics = o.penaltyEpsilon;
  o.penaltyEpsilonSafety = o.penaltyEpsilon;
  o.relCostTolerance = 1e-5;
  o.weights.safety = 1e5;
  return o;
}

// One optimizer run on the default scene: Arg 0 = previous settings, 1 = shipped settings.
void BM_OptimizeDefaultScene(benchmark::State& state) {
  PlanningProblem problem = SceneCase::get().problem;
  const FrontEndResult& fe = defaultScenePath();
  if (!fe.success()) {
    state.SkipWithError("no front-end path on the default scene");
    return;
  }
  ShapeAdaptiveOptimizer optimizer{state.range(0) == 0 ? previousOptions() : shippedOptions()};
  problem.timeBudgetS = 5.0;
  int iterations = 0;
  for (auto _ : state) {
    OptimizerResult r = optimizer.optimize(problem, fe);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["iterations"] = iterations;
  state.SetLabel(fe.frontend);
}
BENCHMARK(BM_OptimizeDefaultScene)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

// Exact verification of the optimised default-scene trajectory: Arg 0 = one FCL query per
// pose, 1 = grouped inflated-window queries (same verdict, see trajectory_verifier.h).
void BM_VerifyDefaultScene(benchmark::State& state) {
  const PlanningProblem& problem = SceneCase::get().problem;
  const FrontEndResult& fe = defaultScenePath();
  if (!fe.success()) {
    state.SkipWithError("no front-end path on the default scene");
    return;
  }
  static const OptimizerResult optimised = [&] {
    PlanningProblem p = problem;
    p.timeBudgetS = 5.0;
    return ShapeAdaptiveOptimizer{shippedOptions()}.optimize(p, fe);
  }();
  VerificationOptions options;
  if (state.range(0) == 0) options.windowInflations.clear();
  VerificationResult v;
  for (auto _ : state) {
    v = verifyTrajectory(problem, optimised.trajectory, options);
    benchmark::DoNotOptimize(v.passed);
  }
  state.counters["poses"] = static_cast<double>(v.posesChecked);
  state.counters["fcl_queries"] = static_cast<double>(v.fclQueries);
  state.SetLabel(v.passed ? "passed" : v.message);
}
BENCHMARK(BM_VerifyDefaultScene)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
