#pragma once
// 6-DoF simulator of the morphing ring quadrotor (paper Eq. 1-3): rigid body with J(r), mass and
// centre of mass from the robot model at the current radius (plus the payload once grasped),
// first-order rotors, the servo under its proportional controller, and the disturbances of
// sim/disturbances.h. Fixed-step RK4; deterministic for a seed.
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include "core/controller_input.h"
#include "core/robot_model.h"
#include "core/vehicle_state.h"
#include "sim/disturbances.h"
#include "sim/imu_errors.h"
#include "sim/rotor_model.h"
#include "sim/servo_model.h"

namespace morphplan {

/** The simulated robot. Not thread-safe. */
class QuadrotorSimulator {
 public:
  /** @param dt integration step, s (1 kHz default); @param seed for gusts and sensor noise. */
  QuadrotorSimulator(RobotModelPtr robot, DisturbanceSettings disturbances, double dt = 0.001,
                     std::uint64_t seed = 1);

  /** Puts the robot in a state, at a radius (servo settled there), with the given rotor thrusts. */
  void reset(const VehicleState& state, double radius, const Eigen::Vector4d& rotorThrusts);
  /** Rotor thrust commands, N (clamped to the rotor limits); with an actuation delay they take
   *  effect that many steps later. */
  void setRotorCommand(const Eigen::Vector4d& thrusts);
  /** Radius the servo controller drives to, m (clamped into [r_min, r_max]). */
  void setRadiusReference(double radius);
  /** Advances one integration step. */
  void step();

  /** Simulation time, s. */
  double time() const { return t_; }
  /** Integration step, s. */
  double dt() const { return dt_; }
  /** True state. */
  const VehicleState& state() const { return state_; }
  /** Actual radius (from the servo angle), m. */
  double radius() const;
  /** Rotor states: nominal thrust k_t Omega^2, N. */
  const Eigen::Vector4d& rotorThrusts() const { return rotors_; }
  /** True wrench [F, tau] produced by the rotors now (after thrust scale and overlap loss). */
  Eigen::Vector4d rotorWrench() const;
  /** What the controller sees: noisy state, accelerations, rotor estimates, radius estimate. */
  ControllerInput measure();
  /** Drag plus wind force acting now (world), N. */
  Eigen::Vector3d disturbanceForce() const;
  /** True mass properties now (payload included once grasped). */
  MassProperties massProperties() const;
  /** True once the payload (if any) is attached. */
  bool payloadAttached() const;
  /** The payload a controller should be told about at reset (known, carried from the start). */
  std::optional<Payload> controllerPayload() const;
  /** The disturbance settings in force. */
  const DisturbanceSettings& disturbances() const { return dist_; }
  /** The rotor command acting now (after the actuation delay), N. */
  const Eigen::Vector4d& appliedRotorCommand() const { return command_; }
  /** Accelerometer bias and vibration (what measure() adds beyond white noise). */
  const ImuErrors& imuErrors() const { return imu_; }

 private:
  using Full = Eigen::Matrix<double, 18, 1>;  // p, v, q, omega, rotor thrusts, servo angle
  struct Frozen {                             // quantities held over one step
    double mass;
    Eigen::Matrix3d J, Jinv, Jdot;
    Eigen::Matrix4d H;
    double thrustFactor;
    Eigen::Vector3d windForce, torque;
  };
  Full derivative(const Full& x, const Frozen& f) const;
  Frozen freeze(double radius) const;
  Full pack() const;
  void unpack(const Full& x);
  void applyDueCommands();
  void addImuErrors(ControllerInput& in);

  RobotModelPtr robot_;
  DisturbanceSettings dist_;
  RotorModel rotorModel_;
  ServoModel servo_;
  double dt_;
  double t_ = 0.0;
  VehicleState state_;
  Eigen::Vector4d rotors_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d command_ = Eigen::Vector4d::Zero();
  double servoAngle_ = 0.0, servoTarget_ = 0.0;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d lastJ_ = Eigen::Matrix3d::Zero();
  double lastJRadius_ = -1.0;
  bool lastJAttached_ = false;
  Eigen::Matrix3d jdot_ = Eigen::Matrix3d::Zero();
  std::vector<std::pair<double, double>> radiusHistory_;
  std::mt19937_64 gustRng_, noiseRng_;
  ImuErrors imu_;
  long delaySteps_ = 0, stepCount_ = 0;
  std::deque<std::pair<long, Eigen::Vector4d>> pendingCommands_;  // (step it acts from, command)
  Eigen::Vector3d lastGyroError_ = Eigen::Vector3d::Zero();
  double lastMeasureTime_ = -1.0;
};

}  // namespace morphplan
