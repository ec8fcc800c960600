// NMPC solve time per control step and closed-loop real-time factor.
#include <benchmark/benchmark.h>

#include "bench/figure8_bench.h"
#include "core/robot_model.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/closed_loop.h"
#include "plugins/controllers/flat_reference.h"
#include "plugins/controllers/nmpc_controller.h"

using namespace morphplan;

namespace {

/** A tracking problem along the 2 m/s figure-eight at time t. */
NmpcProblem figureEightProblem(int horizon, double t, NmpcState& x0) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const FlatReference ref(makeFigureEight(2.0, 2, robot->minRadius(), robot->maxRadius()));
  NmpcProblem pr;
  pr.horizon = horizon;
  pr.model.mass = robot->massProperties(0.17).mass;
  pr.model.inertia = robot->massProperties(0.17).inertia;
  pr.model.update();
  pr.inputMin << 0.6, -0.4, -0.4, -0.05;
  pr.inputMax << 32.0, 0.4, 0.4, 0.05;
  for (int i = 0; i <= horizon; ++i) {
    const ReferencePoint p = ref.at(t + i * pr.stepSeconds);
    NmpcState x;
    x << p.p, p.v, p.q.w(), p.q.x(), p.q.y(), p.q.z(), p.omega;
    pr.stateReference.push_back(x);
    if (i < horizon)
      pr.inputReference.push_back(
          NmpcInput(pr.model.mass * (p.a + Eigen::Vector3d(0, 0, 9.81)).norm(), 0, 0, 0));
  }
  x0 = pr.stateReference[0];
  x0.segment<3>(0) += Eigen::Vector3d(0.05, -0.03, 0.02);
  return pr;
}

}  // namespace

/** One real-time iteration (linearise, Riccati backward pass with box QPs, line-searched rollout). */
static void BM_NmpcRtiIteration(benchmark::State& state) {
  NmpcState x0;
  const NmpcProblem pr = figureEightProblem(static_cast<int>(state.range(0)), 3.0, x0);
  NmpcSolver solver;
  solver.initialize(pr, x0);
  solver.solve(pr, x0, 20, 1e-9);
  for (auto _ : state) {
    NmpcSolver s = solver;
    benchmark::DoNotOptimize(s.solve(pr, x0, 1, 0.0));
  }
}
BENCHMARK(BM_NmpcRtiIteration)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMicrosecond);

/** A full `nmpc` control step: reference sampling, plant at r, RTI, allocation. */
static void BM_NmpcControllerStep(benchmark::State& state) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const PiecewiseTrajectory traj = makeFigureEight(2.0, 2, robot->minRadius(), robot->maxRadius());
  const FlatReference ref(traj);
  NmpcController c(NmpcSettings{});
  c.reset(robot, std::nullopt, traj);
  double t = 0.0;
  for (auto _ : state) {
    const ReferencePoint p = ref.at(t);
    ControllerInput in;
    in.t = t;
    in.state.p = p.p + Eigen::Vector3d(0.02, 0.0, -0.01);
    in.state.v = p.v;
    in.state.q = p.q;
    in.state.omega = p.omega;
    in.radius = p.r;
    benchmark::DoNotOptimize(c.computeThrusts(in));
    t += 0.01;
    if (t > 0.5 * traj.duration()) t = 0.0;
  }
}
BENCHMARK(BM_NmpcControllerStep)->Unit(benchmark::kMicrosecond);

/** 60 s closed loop (1 kHz simulation, 100 Hz control) under the realistic disturbances;
 *  counters real_time_factor = simulated / wall time, real_time_factor_cpu = simulated / CPU time. */
static void BM_ClosedLoop60s(benchmark::State& state) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const PluginRegistry registry = makeBuiltinRegistry();
  const std::string name = state.range(0) == 0 ? "nmpc" : state.range(0) == 1 ? "nmpc_enhanced" : "geometric";
  state.SetLabel(name);
  const DisturbanceSettings d =
      loadDisturbances(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/realistic.yaml");
  const PiecewiseTrajectory traj = makeFigureEight(1.5, 8, robot->minRadius(), robot->maxRadius());
  ClosedLoopOptions o;
  o.duration = 60.0;
  double simulated = 0.0, wall = 0.0, cpu = 0.0;
  for (auto _ : state) {
    ControllerPtr c = registry.makeController(name, Params());
    const ClosedLoopResult r = runClosedLoop(robot, *c, traj, d, o);
    simulated += r.simulatedSeconds;
    wall += r.wallSeconds;
    cpu += r.cpuSeconds;
  }
  state.counters["real_time_factor"] = simulated / wall;
  state.counters["real_time_factor_cpu"] = simulated / cpu;
}
BENCHMARK(BM_ClosedLoop60s)->Arg(0)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond);
