#include "plugins/controllers/nmpc_controller.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/errors.h"
#include "core/flatness.h"

namespace morphplan {

NmpcSettings readNmpcSettings(const Params& p) {
  NmpcSettings s;
  s.horizon = p.getInt("horizon", s.horizon, 1, 200);
  s.stepSeconds = p.getPositive("step_s", s.stepSeconds);
  s.weights.position.setConstant(p.getPositive("q_p", 200.0, true));
  s.weights.velocity.setConstant(p.getPositive("q_v", 1.0, true));
  s.weights.attitude.setConstant(p.getPositive("q_q", 100.0, true));
  s.weights.rates.setConstant(p.getPositive("q_omega", 1.0, true));
  s.weights.input.setConstant(p.getPositive("r", 1.0));
  s.weights.terminalScale = p.getPositive("terminal_scale", 1.0, true);
  s.rateHz = p.getPositive("rate_hz", s.rateHz);
  if (s.rateHz > 1000.0)
    throw InputError(p.context() + ".rate_hz", "must not exceed the 1 kHz simulation rate");
  s.iterationsPerStep = p.getInt("iterations_per_step", s.iterationsPerStep, 1, 100);
  s.initialIterations = p.getInt("initial_iterations", s.initialIterations, 1, 1000);
  s.timeBudgetS = p.getPositive("time_budget_s", s.timeBudgetS, true);
  return s;
}

Eigen::Vector4d ControllerPlant::thrustsFor(const NmpcInput& wrench) const {
  Eigen::Vector4d t = allocationInverse * wrench;
  for (int i = 0; i < 4; ++i)
    t(i) = std::isfinite(t(i)) ? std::clamp(t(i), minRotorThrust, maxRotorThrust) : minRotorThrust;
  return t;
}

NmpcCore::NmpcCore(NmpcSettings settings) : settings_(std::move(settings)) {
  problem_.horizon = settings_.horizon;
  problem_.stepSeconds = settings_.stepSeconds;
  problem_.weights = settings_.weights;
  problem_.stateReference.assign(settings_.horizon + 1, NmpcState::Zero());
  problem_.inputReference.assign(settings_.horizon, NmpcInput::Zero());
}

void NmpcCore::reset(RobotModelPtr robot, const std::optional<Payload>& payload,
                     const PiecewiseTrajectory& reference) {
  if (!robot) throw InputError("nmpc", "no robot model");
  robot_ = std::move(robot);
  payload_ = payload;
  reference_ = FlatReference(reference);
  solver_ = NmpcSolver();
  warm_ = false;
}

ControllerPlant NmpcCore::plantAt(double r) const {
  ControllerPlant plant;
  const double rc = robot_->clampRadius(r);
  plant.mass = robot_->massProperties(rc, payload_ ? &*payload_ : nullptr);
  plant.allocation = robot_->allocation(rc, plant.mass.com);
  plant.allocationInverse = plant.allocation.inverse();
  plant.minRotorThrust = robot_->actuators().minRotorThrust;
  plant.maxRotorThrust = robot_->actuators().maxRotorThrust;
  const double span = plant.maxRotorThrust - plant.minRotorThrust;
  plant.inputMin(0) = 4.0 * plant.minRotorThrust;
  plant.inputMax(0) = 4.0 * plant.maxRotorThrust;
  // Torque box: what differential thrust reaches about mid-range thrust (a box inside the
  // polytope H [t_min, t_max]^4 along each axis); the clamp in thrustsFor handles the rest.
  for (int j = 1; j < 4; ++j) {
    const double m = 0.5 * span * plant.allocation.row(j).cwiseAbs().sum();
    plant.inputMin(j) = -m;
    plant.inputMax(j) = m;
  }
  return plant;
}

NmpcInput NmpcCore::solve(const ControllerInput& input, const ControllerPlant& plant,
                          const Eigen::Vector3d& modelForce) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (!robot_) throw InputError("nmpc", "computeThrusts before reset");
  problem_.model.mass = plant.mass.mass;
  problem_.model.inertia = plant.mass.inertia;
  problem_.model.externalForce = modelForce;
  problem_.model.update();
  problem_.inputMin = plant.inputMin;
  problem_.inputMax = plant.inputMax;

  NmpcState x0;
  const Eigen::Quaterniond q = input.state.q.normalized();
  x0 << input.state.p, input.state.v, q.w(), q.x(), q.y(), q.z(), input.state.omega;
  Eigen::Vector4d prev(q.w(), q.x(), q.y(), q.z());
  const Eigen::Matrix3d& J = plant.mass.inertia;
  for (int i = 0; i <= settings_.horizon; ++i) {
    const ReferencePoint ref = reference_.at(input.t + i * settings_.stepSeconds);
    Eigen::Vector4d qr(ref.q.w(), ref.q.x(), ref.q.y(), ref.q.z());
    if (qr.dot(prev) < 0.0) qr = -qr;  // same hemisphere as the state, no unwinding
    prev = qr;
    NmpcState& xr = problem_.stateReference[i];
    xr << ref.p, ref.v, qr, ref.omega;
    if (i < settings_.horizon) {
      NmpcInput& ur = problem_.inputReference[i];
      ur(0) = plant.mass.mass * (ref.a + Eigen::Vector3d(0, 0, kGravity)).norm();
      ur.tail<3>() = J * ref.omegaDot + ref.omega.cross(J * ref.omega);
    }
  }
  // What is left of the step's budget for the solver (a tiny positive value, not 0 = "no limit",
  // when the set-up already used it all).
  auto remaining = [&] {
    if (settings_.timeBudgetS <= 0.0) return 0.0;
    return std::max(1e-9, settings_.timeBudgetS - std::chrono::duration<double>(Clock::now() - t0).count());
  };
  if (!warm_) {
    solver_.initialize(problem_, x0);
    stats_ = solver_.solve(problem_, x0, settings_.initialIterations, 1e-9, remaining());
    warm_ = true;
  } else {
    solver_.shift((1.0 / settings_.rateHz) / settings_.stepSeconds);
    stats_ = solver_.solve(problem_, x0, settings_.iterationsPerStep, 0.0, remaining());
  }
  stats_.wallTimeS = std::chrono::duration<double>(Clock::now() - t0).count();
  NmpcInput u = solver_.inputs()[0];
  if (!u.allFinite()) {
    // Never hand a NaN to the rotors: fall back to the reference input and restart cold.
    u = problem_.inputReference[0].cwiseMax(plant.inputMin).cwiseMin(plant.inputMax);
    warm_ = false;
  }
  return u;
}

void NmpcController::reset(RobotModelPtr robot, const std::optional<Payload>& payload,
                           const PiecewiseTrajectory& reference) {
  core_.reset(std::move(robot), payload, reference);
}

bool NmpcController::replaceReference(const PiecewiseTrajectory& reference) {
  core_.replaceReference(reference);
  return true;
}

Eigen::Vector4d NmpcController::computeThrusts(const ControllerInput& input) {
  const ControllerPlant plant = core_.plantAt(input.radius);
  return plant.thrustsFor(core_.solve(input, plant));
}

}  // namespace morphplan
