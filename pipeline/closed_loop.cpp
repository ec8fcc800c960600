#include "pipeline/closed_loop.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>

#include "core/errors.h"
#include "core/flatness.h"
#include "plugins/controllers/flat_reference.h"
#include "sim/quadrotor_simulator.h"

namespace morphplan {

ClosedLoopResult runClosedLoop(RobotModelPtr robot, Controller& controller,
                               const PiecewiseTrajectory& reference, const DisturbanceSettings& disturbances,
                               const ClosedLoopOptions& options) {
  if (reference.empty()) throw InputError("trajectory", "empty reference trajectory");
  const auto wallStart = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  const FlatReference flat(reference, options.yaw);
  QuadrotorSimulator sim(robot, disturbances, options.simDt, options.seed);

  const ReferencePoint ref0 = flat.at(0.0);
  VehicleState s0;
  s0.p = ref0.p;
  s0.v = ref0.v;
  s0.q = ref0.q;
  s0.omega = ref0.omega;
  sim.reset(s0, ref0.r, Eigen::Vector4d::Zero());
  {
    const MassProperties mp = sim.massProperties();
    const Eigen::Matrix4d H = robot->allocation(sim.radius(), mp.com);
    Eigen::Vector4d w;
    w << mp.mass * (ref0.a + Eigen::Vector3d(0, 0, kGravity)).norm(), Eigen::Vector3d::Zero();
    sim.reset(s0, ref0.r, H.inverse() * w);
  }
  controller.reset(robot, sim.controllerPayload(), reference);

  const double period = controller.period();
  if (!(period > 0.0)) throw InputError("controller", "non-positive control period");
  const int substeps = std::max(1, static_cast<int>(std::lround(period / options.simDt)));
  const double T = reference.duration();
  const double runTime = options.duration > 0.0 ? std::min(options.duration, T) : T;
  const long steps = static_cast<long>(std::floor(runTime / (substeps * options.simDt) + 1e-9));

  ClosedLoopResult result;
  result.rows.reserve(static_cast<std::size_t>(steps) + 1);
  double sumSq = 0.0;
  for (long k = 0; k <= steps; ++k) {
    const ControllerInput in = sim.measure();
    const Eigen::Vector4d thrusts = controller.computeThrusts(in);
    const ReferencePoint ref = flat.at(sim.time());
    TrackRow row;
    row.t = sim.time();
    row.pRef = ref.p;
    row.vRef = ref.v;
    row.qRef = ref.q;
    row.rRef = ref.r;
    row.p = sim.state().p;
    row.v = sim.state().v;
    row.q = sim.state().q;
    row.r = sim.radius();
    row.thrusts = thrusts;
    row.forceEstimate = controller.externalForceEstimate();
    row.forceTrue = sim.disturbanceForce();
    result.rows.push_back(row);
    const double e = (row.p - row.pRef).norm();
    if (!std::isfinite(e) || !thrusts.allFinite()) {
      result.diverged = true;
      result.divergence = "non-finite state or command at t = " + std::to_string(row.t) + " s";
      break;
    }
    sumSq += e * e;
    result.maxError = std::max(result.maxError, e);
    if (e > options.divergenceBound) {
      result.diverged = true;
      std::ostringstream os;
      os << "position error " << e << " m > " << options.divergenceBound << " m at t = " << row.t << " s";
      result.divergence = os.str();
      break;
    }
    if (k == steps) break;
    sim.setRotorCommand(thrusts);
    for (int j = 0; j < substeps; ++j) {
      sim.setRadiusReference(reference.evaluate(std::min(T, sim.time()), 0)(3));
      sim.step();
    }
  }
  result.rmse = std::sqrt(sumSq / static_cast<double>(result.rows.size()));
  result.simulatedSeconds = sim.time();
  result.cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

}  // namespace morphplan
