#pragma once
// What a controller sees at each control step. It lives in core because both sides of the loop
// need it: the simulator produces it (sim/) and every controller consumes it (plugins/api/).
#include <Eigen/Core>

#include "core/vehicle_state.h"

namespace morphplan {

/** What a controller sees at each control step. */
struct ControllerInput {
  /** Time, s. */
  double t = 0.0;
  /** Estimated state (with IMU noise when enabled). */
  VehicleState state;
  /** Measured linear acceleration in the world frame (including gravity removal), m/s^2. */
  Eigen::Vector3d measuredAcceleration = Eigen::Vector3d::Zero();
  /** Measured angular acceleration (body), rad/s^2 — or finite differences of gyro. */
  Eigen::Vector3d measuredAngularAcceleration = Eigen::Vector3d::Zero();
  /** Rotor thrust estimates from the rotor states, N. */
  Eigen::Vector4d rotorThrusts = Eigen::Vector4d::Zero();
  /** Estimated radius (from the servo angle), m. */
  double radius = 0.211;
};

}  // namespace morphplan
