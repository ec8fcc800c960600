#include "sim/imu_errors.h"

#include <cmath>

#include "core/errors.h"
#include "core/flatness.h"
#include "sim/random.h"

namespace morphplan {

namespace {

// Run-in at reset: 0.25 s is over 30 time constants of the slowest filter the checks below allow
// to matter (band-pass decay 1 / (pi B), low-pass about 1 / (2 pi fc)) at the shipped figures.
constexpr double kRunInSeconds = 0.25;

Eigen::Vector3d filter(std::vector<Biquad>& cascade, Eigen::Vector3d x) {
  for (Biquad& f : cascade) x = f.update(x);
  return x;
}

void checkBelowNyquist(double hz, double fs, const std::string& key) {
  if (!(hz < 0.5 * fs)) {
    throw InputError("disturbances: " + key,
                     "must be below half the simulation rate (" + std::to_string(0.5 * fs) + " Hz)");
  }
}

}  // namespace

double hoverRotorFrequency(double massKg, double thrustCoefficientNPerRpm2) {
  return std::sqrt(massKg * kGravity / (4.0 * thrustCoefficientNPerRpm2)) / 60.0;
}

ImuErrors::ImuErrors(const DisturbanceSettings& settings, double hoverFrequencyHz, double dt,
                     std::uint64_t seed)
    : d_(settings), dt_(dt), seed_(seed), rng_(splitmix(seed ^ 0xA3C59AC2F1B2E4D7ULL)) {
  biasOn_ = d_.accelBiasEnabled;
  vibrationOn_ = d_.vibrationEnabled && (d_.vibrationAccelStd > 0.0 || d_.vibrationGyroStd > 0.0);
  if (vibrationOn_) {
    const double fs = 1.0 / dt_;
    centreHz_ = d_.vibrationFrequency > 0.0 ? d_.vibrationFrequency : hoverFrequencyHz;
    checkBelowNyquist(centreHz_ + 0.5 * d_.vibrationBandwidth, fs,
                      "vibration.frequency_hz + bandwidth_hz / 2");
    if (d_.vibrationBandwidth >= 2.0 * centreHz_)
      throw InputError("disturbances: vibration.bandwidth_hz", "must be below twice the centre frequency");
    // Two equal sections of width B / sqrt(sqrt(2) - 1) make a cascade of -3 dB width B.
    const Biquad section =
        Biquad::bandPass(centreHz_, d_.vibrationBandwidth / std::sqrt(std::sqrt(2.0) - 1.0), fs);
    accelBand_ = {section, section};
    gyroBand_ = accelBand_;
    accelScale_ = d_.vibrationAccelStd / Biquad::whiteNoiseGain(accelBand_);
    gyroScale_ = d_.vibrationGyroStd / Biquad::whiteNoiseGain(gyroBand_);
    if (d_.accelLowpass > 0.0) {
      checkBelowNyquist(d_.accelLowpass, fs, "vibration.accelerometer_lowpass_hz");
      accelLow_ = Biquad::lowPass(d_.accelLowpass, fs);
    }
    if (d_.gyroLowpass > 0.0) {
      checkBelowNyquist(d_.gyroLowpass, fs, "vibration.gyro_lowpass_hz");
      gyroLow_ = Biquad::lowPass(d_.gyroLowpass, fs);
    }
  }
  reset();
}

Eigen::Vector3d ImuErrors::draw3(double scale) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = scale * standardGaussian(rng_);
  return v;
}

void ImuErrors::reset() {
  rng_.seed(splitmix(seed_ ^ 0xA3C59AC2F1B2E4D7ULL));
  bias_ = biasOn_ ? d_.accelBiasInitial : Eigen::Vector3d::Zero();
  for (std::vector<Biquad>* band : {&accelBand_, &gyroBand_})
    for (Biquad& f : *band) f.clear();
  accelLow_.clear();
  gyroLow_.clear();
  rawAccelVibration_.setZero();
  rawGyroVibration_.setZero();
  accelVibration_.setZero();
  gyroVibration_.setZero();
  if (!vibrationOn_) return;
  const long runIn = std::lround(kRunInSeconds / dt_);
  for (long i = 0; i < runIn; ++i) stepVibration();
}

void ImuErrors::stepVibration() {
  // Only the configured axes draw, so a zero amplitude costs nothing and changes nothing.
  if (accelScale_ > 0.0) {
    rawAccelVibration_ = filter(accelBand_, draw3(accelScale_));
    accelVibration_ = accelLow_.update(rawAccelVibration_);
  }
  if (gyroScale_ > 0.0) {
    rawGyroVibration_ = filter(gyroBand_, draw3(gyroScale_));
    gyroVibration_ = gyroLow_.update(rawGyroVibration_);
  }
}

void ImuErrors::step() {
  if (biasOn_ && d_.accelBiasRandomWalk > 0.0) bias_ += draw3(d_.accelBiasRandomWalk * std::sqrt(dt_));
  if (vibrationOn_) stepVibration();
}

}  // namespace morphplan
