#include "plugins/controllers/enhanced_controller.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "core/errors.h"
#include "core/flatness.h"

namespace morphplan {

EnhancedSettings readEnhancedSettings(const Params& p) {
  EnhancedSettings s;
  s.nmpc = readNmpcSettings(p);
  s.accelerationCutoffHz = p.getPositive("acceleration_cutoff_hz", s.accelerationCutoffHz);
  s.angularCutoffHz = p.getPositive("angular_cutoff_hz", s.angularCutoffHz);
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"acceleration_cutoff_hz", s.accelerationCutoffHz},
        {"angular_cutoff_hz", s.angularCutoffHz}}) {
    if (value >= 0.5 * s.nmpc.rateHz)
      throw InputError(p.context() + "." + key, "must be below half the control rate (" +
                                                    std::to_string(0.5 * s.nmpc.rateHz) + " Hz)");
  }
  s.forceCompensation = p.getBool("force_compensation", s.forceCompensation);
  s.lateralForceInModel = p.getBool("lateral_force_in_model", s.lateralForceInModel);
  s.indi = p.getBool("indi", s.indi);
  s.maxForceRatio = p.getPositive("max_force_ratio", s.maxForceRatio);
  return s;
}

EnhancedController::EnhancedController(EnhancedSettings settings)
    : settings_(std::move(settings)),
      core_(settings_.nmpc),
      accelFilter_(settings_.accelerationCutoffHz, settings_.nmpc.rateHz),
      angAccelFilter_(settings_.angularCutoffHz, settings_.nmpc.rateHz),
      thrustForceFilter_(settings_.accelerationCutoffHz, settings_.nmpc.rateHz),
      thrustTorqueFilter_(settings_.angularCutoffHz, settings_.nmpc.rateHz) {}

void EnhancedController::reset(RobotModelPtr robot, const std::optional<Payload>& payload,
                               const PiecewiseTrajectory& reference) {
  core_.reset(std::move(robot), payload, reference);
  accelFilter_.reset();
  angAccelFilter_.reset();
  thrustForceFilter_.reset();
  thrustTorqueFilter_.reset();
  force_.setZero();
  tauIndi_.setZero();
}

bool EnhancedController::replaceReference(const PiecewiseTrajectory& reference) {
  core_.replaceReference(reference);
  return true;
}

Eigen::Vector4d EnhancedController::computeThrusts(const ControllerInput& input) {
  const ControllerPlant plant = core_.plantAt(input.radius);
  const double m = plant.mass.mass;
  const Eigen::Matrix3d& J = plant.mass.inertia;
  const Eigen::Vector3d zB = input.state.q.normalized() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d g(0.0, 0.0, -kGravity);

  // Eq. 15 with the acceleration and the rotor-state thrust through the same filter.
  const Eigen::Vector3d aF = accelFilter_.update(input.measuredAcceleration);
  // The thrust vector is filtered in the world frame (not the scalar thrust times today's z_B),
  // so a rotating thrust axis does not leak into the estimate.
  const Eigen::Vector3d thrustF =
      thrustForceFilter_.update(plant.allocation.row(0).dot(input.rotorThrusts) * zB);
  Eigen::Vector3d f = m * aF - m * g - thrustF;
  const double fMax = settings_.maxForceRatio * m * kGravity;
  if (f.norm() > fMax) f *= fMax / f.norm();
  force_ = settings_.forceCompensation ? f : Eigen::Vector3d::Zero();

  const Eigen::Vector3d lateral = force_ - force_.dot(zB) * zB;
  const NmpcInput u =
      core_.solve(input, plant, settings_.lateralForceInModel ? lateral : Eigen::Vector3d::Zero());

  // Eq. 16; with the lateral part in the model only the part along z_B is left to compensate.
  // (|| F_u z_B - (F_ext . z_B) z_B || = F_u - z_B . F_ext while the thrust stays positive.)
  const double fDes = settings_.lateralForceInModel ? u(0) - force_.dot(zB) : (u(0) * zB - force_).norm();

  // Eq. 17: INDI about the filtered torque the rotors actually produce.
  const Eigen::Vector3d tauF =
      plant.allocation.bottomRows<3>() * thrustTorqueFilter_.update(input.rotorThrusts);
  const Eigen::Vector3d wDotF = angAccelFilter_.update(input.measuredAngularAcceleration);
  const Eigen::Vector3d w = input.state.omega;
  const Eigen::Vector3d tauU = u.tail<3>();
  if (settings_.indi) {
    const Eigen::Vector3d wDotD = J.inverse() * (tauU - w.cross(J * w));
    tauIndi_ = tauF + J * (wDotD - wDotF);
  } else {
    tauIndi_ = tauU;
  }
  NmpcInput wrench;
  wrench << fDes, tauIndi_;
  return plant.thrustsFor(wrench);
}

}  // namespace morphplan
