#include "sim/quadrotor_simulator.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/flatness.h"
#include "sim/random.h"

namespace morphplan {

QuadrotorSimulator::QuadrotorSimulator(RobotModelPtr robot, DisturbanceSettings disturbances, double dt,
                                       std::uint64_t seed)
    : robot_(std::move(robot)),
      dist_(std::move(disturbances)),
      rotorModel_(robot_->actuators().motorTimeConstant * dist_.rotorTimeConstantScale,
                  robot_->actuators().minRotorThrust, robot_->actuators().maxRotorThrust),
      servo_(robot_->actuators().servoTimeConstant),
      dt_(dt),
      gustRng_(splitmix(seed)),
      noiseRng_(splitmix(seed ^ 0x5A5A5A5A5A5A5A5AULL)),
      imu_(dist_,
           hoverRotorFrequency(robot_->massProperties(robot_->maxRadius()).mass,
                               robot_->actuators().thrustCoefficient),
           dt, seed) {
  if (!(dt_ > 0.0) || dt_ > 0.01) throw InputError("simulator", "integration step must be in (0, 0.01] s");
  delaySteps_ = std::lround(dist_.actuationDelay / dt_);
  reset(VehicleState{}, robot_->maxRadius(), Eigen::Vector4d::Zero());
}

void QuadrotorSimulator::reset(const VehicleState& state, double radius,
                               const Eigen::Vector4d& rotorThrusts) {
  t_ = 0.0;
  state_ = state;
  state_.q.normalize();
  rotors_ = rotorModel_.clampCommand(rotorThrusts);
  command_ = rotors_;
  servoAngle_ = robot_->servoAngle(robot_->clampRadius(radius));
  servoTarget_ = servoAngle_;
  lastJRadius_ = -1.0;
  jdot_.setZero();
  radiusHistory_.clear();
  radiusHistory_.emplace_back(0.0, this->radius());
  gust_.setZero();
  if (dist_.windEnabled && dist_.gustStd > 0.0) {
    for (int i = 0; i < 3; ++i) gust_(i) = dist_.gustStd * standardGaussian(gustRng_);
  }
  stepCount_ = 0;
  pendingCommands_.clear();
  imu_.reset();
  lastMeasureTime_ = -1.0;
}

void QuadrotorSimulator::setRotorCommand(const Eigen::Vector4d& thrusts) {
  if (delaySteps_ == 0) {
    command_ = rotorModel_.clampCommand(thrusts);
    return;
  }
  pendingCommands_.emplace_back(stepCount_ + delaySteps_, rotorModel_.clampCommand(thrusts));
}

void QuadrotorSimulator::applyDueCommands() {
  while (!pendingCommands_.empty() && pendingCommands_.front().first <= stepCount_) {
    command_ = pendingCommands_.front().second;
    pendingCommands_.pop_front();
  }
}

void QuadrotorSimulator::setRadiusReference(double radius) {
  if (!std::isfinite(radius)) radius = robot_->maxRadius();
  servoTarget_ = robot_->servoAngle(robot_->clampRadius(radius));
}

double QuadrotorSimulator::radius() const {
  return robot_->radiusFromServoAngle(servoAngle_);
}

bool QuadrotorSimulator::payloadAttached() const {
  return dist_.payloadEnabled && t_ >= dist_.graspTime;
}

std::optional<Payload> QuadrotorSimulator::controllerPayload() const {
  if (dist_.payloadEnabled && dist_.payloadKnownToController && dist_.graspTime <= 0.0) return dist_.payload;
  return std::nullopt;
}

MassProperties QuadrotorSimulator::massProperties() const {
  return robot_->massProperties(radius(), payloadAttached() ? &dist_.payload : nullptr);
}

QuadrotorSimulator::Frozen QuadrotorSimulator::freeze(double r) const {
  Frozen f;
  const MassProperties mp = robot_->massProperties(r, payloadAttached() ? &dist_.payload : nullptr);
  f.mass = mp.mass;
  f.J = mp.inertia;
  f.Jinv = mp.inertia.inverse();
  f.Jdot = dist_.inertiaRateTorque ? jdot_ : Eigen::Matrix3d::Zero();
  f.H = robot_->allocation(r, mp.com);
  f.thrustFactor =
      dist_.thrustScale * (1.0 - RotorModel::overlapLoss(r, robot_->minRadius(), dist_.overlapOnsetRadius,
                                                         dist_.overlapThrustLoss));
  f.windForce = dist_.windEnabled ? Eigen::Vector3d(dist_.windMeanForce + gust_) : Eigen::Vector3d::Zero();
  f.torque = (dist_.torqueEnabled && t_ >= dist_.torqueStart && t_ < dist_.torqueEnd)
                 ? dist_.externalTorque
                 : Eigen::Vector3d::Zero();
  return f;
}

QuadrotorSimulator::Full QuadrotorSimulator::pack() const {
  Full x;
  x << state_.p, state_.v, state_.q.w(), state_.q.x(), state_.q.y(), state_.q.z(), state_.omega, rotors_,
      servoAngle_;
  return x;
}

void QuadrotorSimulator::unpack(const Full& x) {
  state_.p = x.segment<3>(0);
  state_.v = x.segment<3>(3);
  state_.q = Eigen::Quaterniond(x(6), x(7), x(8), x(9)).normalized();
  state_.omega = x.segment<3>(10);
  rotors_ = x.segment<4>(13);
  servoAngle_ = x(17);
}

QuadrotorSimulator::Full QuadrotorSimulator::derivative(const Full& x, const Frozen& f) const {
  const Eigen::Vector3d v = x.segment<3>(3);
  const Eigen::Quaterniond q(x(6), x(7), x(8), x(9));
  const Eigen::Vector3d w = x.segment<3>(10);
  const Eigen::Vector4d t = x.segment<4>(13);
  const Eigen::Vector4d wrench = f.H * (f.thrustFactor * t);
  Eigen::Vector3d force = wrench(0) * (q.normalized() * Eigen::Vector3d::UnitZ()) + f.windForce;
  if (dist_.dragEnabled) force -= dist_.dragLinear * v + dist_.dragQuadratic * v.norm() * v;
  Full d;
  d.segment<3>(0) = v;
  d.segment<3>(3) = force / f.mass + Eigen::Vector3d(0, 0, -kGravity);
  const Eigen::Quaterniond qd = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  d.segment<4>(6) << 0.5 * qd.w(), 0.5 * qd.x(), 0.5 * qd.y(), 0.5 * qd.z();
  // d(J w)/dt = tau - w x J w  =>  J w_dot = tau - w x J w - J_dot w (the morphing body).
  d.segment<3>(10) = f.Jinv * (wrench.tail<3>() + f.torque - w.cross(f.J * w) - f.Jdot * w);
  d.segment<4>(13) = rotorModel_.derivative(t, command_);
  d(17) = servo_.derivative(x(17), servoTarget_);
  return d;
}

Eigen::Vector4d QuadrotorSimulator::rotorWrench() const {
  const Frozen f = freeze(radius());
  return f.H * (f.thrustFactor * rotors_);
}

Eigen::Vector3d QuadrotorSimulator::disturbanceForce() const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  if (dist_.windEnabled) f += dist_.windMeanForce + gust_;
  if (dist_.dragEnabled) f -= dist_.dragLinear * state_.v + dist_.dragQuadratic * state_.v.norm() * state_.v;
  return f;
}

void QuadrotorSimulator::step() {
  applyDueCommands();
  const double r = radius();
  const Frozen f = freeze(r);
  if (lastJRadius_ >= 0.0 && lastJAttached_ == payloadAttached())
    jdot_ = (f.J - lastJ_) / dt_;
  else
    jdot_.setZero();
  lastJ_ = f.J;
  lastJRadius_ = r;
  lastJAttached_ = payloadAttached();
  Frozen fj = f;
  fj.Jdot = dist_.inertiaRateTorque ? jdot_ : Eigen::Matrix3d::Zero();

  const Full x = pack();
  const Full k1 = derivative(x, fj);
  const Full k2 = derivative(x + 0.5 * dt_ * k1, fj);
  const Full k3 = derivative(x + 0.5 * dt_ * k2, fj);
  const Full k4 = derivative(x + dt_ * k3, fj);
  unpack(x + (dt_ / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  t_ += dt_;
  ++stepCount_;
  if (imu_.active()) imu_.step();
  const double lo =
      std::min(robot_->actuators().servoAngleAtMinRadius, robot_->actuators().servoAngleAtMaxRadius);
  const double hi =
      std::max(robot_->actuators().servoAngleAtMinRadius, robot_->actuators().servoAngleAtMaxRadius);
  servoAngle_ = std::clamp(servoAngle_, lo, hi);

  if (dist_.windEnabled && dist_.gustStd > 0.0) {
    const double a = std::exp(-dt_ / dist_.gustTimeConstant);
    const double s = dist_.gustStd * std::sqrt(1.0 - a * a);
    for (int i = 0; i < 3; ++i) gust_(i) = a * gust_(i) + s * standardGaussian(gustRng_);
  }
  radiusHistory_.emplace_back(t_, radius());
  // Keep only what the lag needs.
  const double keep =
      dist_.radiusKnowledge == RadiusKnowledge::Lagged ? dist_.modelLagSeconds + 2.0 * dt_ : 0.0;
  std::size_t drop = 0;
  while (drop + 1 < radiusHistory_.size() && radiusHistory_[drop + 1].first <= t_ - keep) ++drop;
  if (drop > 256)
    radiusHistory_.erase(radiusHistory_.begin(), radiusHistory_.begin() + static_cast<long>(drop));
}

ControllerInput QuadrotorSimulator::measure() {
  ControllerInput in;
  in.t = t_;
  in.state = state_;
  const Frozen f = freeze(radius());
  const Full d = derivative(pack(), f);
  in.measuredAcceleration = d.segment<3>(3);
  in.measuredAngularAcceleration = d.segment<3>(10);
  in.rotorThrusts = rotors_;
  switch (dist_.radiusKnowledge) {
    case RadiusKnowledge::Actual: in.radius = radius(); break;
    case RadiusKnowledge::Nominal: in.radius = robot_->maxRadius(); break;
    case RadiusKnowledge::Lagged: {
      in.radius = radiusHistory_.front().second;
      for (const auto& h : radiusHistory_) {
        if (h.first <= t_ - dist_.modelLagSeconds + 1e-12) in.radius = h.second;
      }
      break;
    }
  }
  if (dist_.imuNoiseEnabled) {
    auto noise3 = [&](double s) {
      return s > 0.0 ? Eigen::Vector3d(s * standardGaussian(noiseRng_), s * standardGaussian(noiseRng_),
                                       s * standardGaussian(noiseRng_))
                     : Eigen::Vector3d::Zero();
    };
    in.state.p += noise3(dist_.positionNoise);
    in.state.v += noise3(dist_.velocityNoise);
    const Eigen::Vector3d dth = noise3(dist_.attitudeNoise);
    if (dth.norm() > 0.0)
      in.state.q =
          (in.state.q * Eigen::Quaterniond(Eigen::AngleAxisd(dth.norm(), dth.normalized()))).normalized();
    in.state.omega += noise3(dist_.gyroNoise);
    in.measuredAcceleration += noise3(dist_.accelerometerNoise);
    in.measuredAngularAcceleration += noise3(dist_.angularAccelerationNoise);
  }
  if (imu_.active()) addImuErrors(in);
  return in;
}

void QuadrotorSimulator::addImuErrors(ControllerInput& in) {
  // Body-frame sensor errors; the controllers' acceleration is in the world frame.
  in.measuredAcceleration += state_.q * imu_.accelerometerError();
  const Eigen::Vector3d g = imu_.gyroError();
  in.state.omega += g;
  // The angular acceleration is a differentiated gyro: it sees the gyro error's change since the
  // last reading.
  if (lastMeasureTime_ >= 0.0 && t_ > lastMeasureTime_)
    in.measuredAngularAcceleration += (g - lastGyroError_) / (t_ - lastMeasureTime_);
  lastGyroError_ = g;
  lastMeasureTime_ = t_;
}

}  // namespace morphplan
