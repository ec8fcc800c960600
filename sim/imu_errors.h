#pragma once
// On-board errors of the accelerometer and gyro beyond white noise: the accelerometer bias as a
// random walk, and rotor vibration as band-limited noise followed by the flight controller's
// IMU low-pass (docs/CONTROL.md, "On-board effects"). The band-pass is fourth order (two
// second-order sections), so its skirts are 40 dB/decade and little of the noise falls far from
// the rotor line. Advanced once per simulation step from its
// own seeded stream, so switching it on leaves the gust and noise streams unchanged.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/biquad.h"
#include "sim/disturbances.h"

namespace morphplan {

/** Bias and vibration of the IMU, body frame. */
class ImuErrors {
 public:
  /** @param hoverFrequencyHz the vibration centre when the settings leave it at 0;
   *  @param dt simulation step, s. InputError when a frequency is not below half the step rate. */
  ImuErrors(const DisturbanceSettings& settings, double hoverFrequencyHz, double dt, std::uint64_t seed);

  /** Bias back to its initial value; vibration filters run in to their stationary state. */
  void reset();
  /** Advances the bias and the vibration by one simulation step. */
  void step();
  /** True when any bias or vibration is configured. */
  bool active() const { return biasOn_ || vibrationOn_; }

  /** What the accelerometer reads in addition to the truth: bias + filtered vibration, m/s^2. */
  Eigen::Vector3d accelerometerError() const { return bias_ + accelVibration_; }
  /** What the gyro reads in addition to the truth (filtered vibration), rad/s. */
  const Eigen::Vector3d& gyroError() const { return gyroVibration_; }
  /** The accelerometer bias now, m/s^2. */
  const Eigen::Vector3d& bias() const { return bias_; }
  /** Accelerometer vibration before the IMU low-pass, m/s^2. */
  const Eigen::Vector3d& rawAccelerometerVibration() const { return rawAccelVibration_; }
  /** Gyro vibration before the IMU low-pass, rad/s. */
  const Eigen::Vector3d& rawGyroVibration() const { return rawGyroVibration_; }
  /** Centre of the vibration band in force, Hz. */
  double vibrationFrequency() const { return centreHz_; }

 private:
  Eigen::Vector3d draw3(double scale);
  void stepVibration();

  DisturbanceSettings d_;
  double dt_, centreHz_ = 0.0;
  bool biasOn_ = false, vibrationOn_ = false;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::vector<Biquad> accelBand_, gyroBand_;
  Biquad accelLow_, gyroLow_;
  double accelScale_ = 0.0, gyroScale_ = 0.0;  // white-noise std into the band-pass
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rawAccelVibration_ = Eigen::Vector3d::Zero(), rawGyroVibration_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accelVibration_ = Eigen::Vector3d::Zero(), gyroVibration_ = Eigen::Vector3d::Zero();
};

/** Rotor rotation frequency at hover, Hz: Omega = sqrt(m g / (4 k_t)) rpm, k_t in N per rpm^2. */
double hoverRotorFrequency(double massKg, double thrustCoefficientNPerRpm2);

}  // namespace morphplan
