#pragma once
// Disturbance settings of the closed-loop simulator, loaded from YAML (configs/disturbances/).
// Every effect is switchable; the same settings apply to every controller in a comparison.
// docs/CONTROL.md writes the model down.
#include <Eigen/Core>
#include <limits>
#include <string>

#include "core/params.h"
#include "core/payload.h"

namespace morphplan {

/** What the controller is told about the radius (and so about J(r), H_k(r), com(r)). */
enum class RadiusKnowledge {
  /** The servo angle estimate, i.e. the actual radius. */
  Actual,
  /** The actual radius delayed by `modelLagSeconds`. */
  Lagged,
  /** Always the nominal (largest) radius: the controller ignores morphing. */
  Nominal
};

/** All disturbance settings; defaults are "no disturbance". */
struct DisturbanceSettings {
  // Aerodynamic drag on the body, F = -k1 v - k2 |v| v (world, still air).
  bool dragEnabled = false;
  double dragLinear = 0.0;     ///< N per m/s
  double dragQuadratic = 0.0;  ///< N per (m/s)^2

  // Effects of morphing.
  RadiusKnowledge radiusKnowledge = RadiusKnowledge::Actual;
  double modelLagSeconds = 0.0;
  /** Thrust lost to blade overlap: fraction at r_min, falling linearly to 0 at overlapOnsetRadius. */
  double overlapThrustLoss = 0.0;
  double overlapOnsetRadius = 0.0;
  /** Include the J_dot omega term of the morphing body in the true rotational dynamics. */
  bool inertiaRateTorque = true;

  // Actual rotor thrust = thrustScale * nominal (thrust-coefficient mismatch).
  double thrustScale = 1.0;
  /** True motor time constant = this times the identified one (the robot's motor_time_constant_s). */
  double rotorTimeConstantScale = 1.0;
  /** Rotor commands take effect this long after they are given, s (rounded to whole steps). */
  double actuationDelay = 0.0;

  // Payload grasped at graspTime (mass and inertia join the true model).
  bool payloadEnabled = false;
  double graspTime = 0.0;
  bool payloadKnownToController = false;
  Payload payload;

  // Wind force: constant mean plus a first-order Gauss-Markov gust per axis (seeded).
  bool windEnabled = false;
  Eigen::Vector3d windMeanForce = Eigen::Vector3d::Zero();  ///< N
  double gustStd = 0.0;                                     ///< N, stationary standard deviation
  double gustTimeConstant = 0.5;                            ///< s

  // External torque (body frame) applied during [torqueStart, torqueEnd).
  bool torqueEnabled = false;
  Eigen::Vector3d externalTorque = Eigen::Vector3d::Zero();  ///< N m
  double torqueStart = 0.0;
  double torqueEnd = std::numeric_limits<double>::infinity();

  // Sensor noise (white, seeded) on what the controller sees.
  bool imuNoiseEnabled = false;
  double positionNoise = 0.0;             ///< m
  double velocityNoise = 0.0;             ///< m/s
  double attitudeNoise = 0.0;             ///< rad
  double gyroNoise = 0.0;                 ///< rad/s
  double accelerometerNoise = 0.0;        ///< m/s^2
  double angularAccelerationNoise = 0.0;  ///< rad/s^2

  // Accelerometer bias (body frame, on the reading only): initial value plus a random walk.
  bool accelBiasEnabled = false;
  Eigen::Vector3d accelBiasInitial = Eigen::Vector3d::Zero();  ///< m/s^2
  double accelBiasRandomWalk = 0.0;                            ///< m/s^2 per sqrt(s)

  // Rotor vibration on the IMU readings (body frame): band-passed white noise, then the IMU low-pass.
  bool vibrationEnabled = false;
  double vibrationFrequency = 0.0;   ///< band centre, Hz; 0 = the rotor frequency at hover
  double vibrationBandwidth = 80.0;  ///< -3 dB width, Hz
  double vibrationAccelStd = 0.0;    ///< stationary std before the low-pass, m/s^2
  double vibrationGyroStd = 0.0;     ///< stationary std before the low-pass, rad/s
  double accelLowpass = 0.0;         ///< IMU low-pass cut-off on the accelerometer, Hz; 0 = none
  double gyroLowpass = 0.0;          ///< IMU low-pass cut-off on the gyro, Hz; 0 = none
};

/** Reads the settings from a Params mapping (unknown keys are errors via finish()). */
DisturbanceSettings disturbancesFromParams(const Params& params);
/** Loads a disturbance YAML file; InputError naming the file and key on any fault. */
DisturbanceSettings loadDisturbances(const std::string& path);
/** Name of a radius-knowledge setting ("actual", "lagged", "nominal"). */
std::string toString(RadiusKnowledge k);

}  // namespace morphplan
