#include "plugins/controllers/geometric_controller.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/flatness.h"
#include "plugins/controllers/thrust_allocation.h"

namespace morphplan {

namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return Eigen::Vector3d(S(2, 1), S(0, 2), S(1, 0));
}

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

}  // namespace

GeometricSettings readGeometricSettings(const Params& p) {
  GeometricSettings s;
  s.positionGain = p.getPositive("position_gain", s.positionGain);
  s.velocityGain = p.getPositive("velocity_gain", s.velocityGain);
  s.attitudeGain = p.getPositive("attitude_gain", s.attitudeGain);
  s.rateGain = p.getPositive("rate_gain", s.rateGain);
  s.rateHz = p.getPositive("rate_hz", s.rateHz);
  if (s.rateHz > 1000.0)
    throw InputError(p.context() + ".rate_hz", "must not exceed the 1 kHz simulation rate");
  return s;
}

void GeometricController::reset(RobotModelPtr robot, const std::optional<Payload>& payload,
                                const PiecewiseTrajectory& reference) {
  if (!robot) throw InputError("geometric", "no robot model");
  robot_ = std::move(robot);
  payload_ = payload;
  reference_ = FlatReference(reference);
}

bool GeometricController::replaceReference(const PiecewiseTrajectory& reference) {
  reference_ = FlatReference(reference);
  return true;
}

bool GeometricController::setYawProfile(const YawProfile& yaw) {
  reference_ = FlatReference(reference_.trajectory(), yaw);
  return true;
}

Eigen::Vector4d GeometricController::computeThrusts(const ControllerInput& input) {
  if (!robot_) throw InputError("geometric", "computeThrusts before reset");
  const double r = robot_->clampRadius(input.radius);
  const MassProperties mp = robot_->massProperties(r, payload_ ? &*payload_ : nullptr);
  const Eigen::Matrix4d H = robot_->allocation(r, mp.com);
  const double m = mp.mass;
  const Eigen::Matrix3d& J = mp.inertia;
  const ReferencePoint ref = reference_.at(input.t);

  const Eigen::Matrix3d R = input.state.q.normalized().toRotationMatrix();
  const Eigen::Vector3d ex = input.state.p - ref.p;
  const Eigen::Vector3d ev = input.state.v - ref.v;
  // Desired force (z up): -k_x e_x - k_v e_v + m g e_3 + m a_d.
  const Eigen::Vector3d fd = -m * settings_.positionGain * ex - m * settings_.velocityGain * ev +
                             m * (ref.a + Eigen::Vector3d(0, 0, kGravity));
  const double f = fd.dot(R.col(2));
  // Desired attitude: b3 along the desired force, heading from the reference attitude.
  Eigen::Matrix3d Rd = ref.R;
  if (fd.norm() > 1e-6) {
    const Eigen::Vector3d b3 = fd.normalized();
    Eigen::Vector3d b2 = b3.cross(ref.R.col(0));
    if (b2.norm() < 1e-6) b2 = ref.R.col(1);
    b2.normalize();
    Rd.col(0) = b2.cross(b3);
    Rd.col(1) = b2;
    Rd.col(2) = b3;
  }
  // Feed-forward rates from the flat reference (exact when the position error is zero).
  const Eigen::Vector3d wd = ref.omega, wdDot = ref.omegaDot;
  const Eigen::Vector3d w = input.state.omega;
  const Eigen::Vector3d eR = 0.5 * vee(Rd.transpose() * R - R.transpose() * Rd);
  const Eigen::Vector3d eW = w - R.transpose() * Rd * wd;
  const Eigen::Vector3d M = -settings_.attitudeGain * (J * eR) - settings_.rateGain * (J * eW) +
                            w.cross(J * w) -
                            J * (hat(w) * R.transpose() * Rd * wd - R.transpose() * Rd * wdDot);
  Eigen::Vector4d wrench;
  wrench << f, M;
  return allocateThrusts(H, wrench, robot_->actuators().minRotorThrust, robot_->actuators().maxRotorThrust);
}

}  // namespace morphplan
