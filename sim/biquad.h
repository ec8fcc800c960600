#pragma once
// Second-order digital filter (one biquad, transposed direct form II) on three axes at once,
// designed by the bilinear transform (R. Bristow-Johnson's audio-EQ cookbook). Used for the
// vibration model: the band-pass that shapes rotor vibration and the flight controller's IMU
// low-pass that follows it.
#include <Eigen/Core>
#include <vector>

namespace morphplan {

/** One second-order section applied to each axis of a 3-vector. */
class Biquad {
 public:
  /** Band-pass with 0 dB gain at its centre: centre and -3 dB width in Hz, sample rate in Hz. */
  static Biquad bandPass(double centreHz, double bandwidthHz, double sampleRateHz);
  /** Second-order Butterworth low-pass (unit DC gain): cut-off and sample rate in Hz. */
  static Biquad lowPass(double cutoffHz, double sampleRateHz);
  /** Pass-through (y = x). */
  Biquad() = default;

  /** Filters one sample per axis and returns the output. */
  Eigen::Vector3d update(const Eigen::Vector3d& x);
  /** Zeroes the filter state. */
  void clear();
  /** Root of the sum of the squared impulse response of a cascade (sections applied in order):
   *  its output std per unit white-noise input std. */
  static double whiteNoiseGain(std::vector<Biquad> cascade);
  /** Magnitude of the frequency response at f Hz. */
  double gainAt(double frequencyHz) const;

 private:
  Biquad(double b0, double b1, double b2, double a0, double a1, double a2, double sampleRateHz);

  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;  // normalised by a0
  double fs_ = 1.0;
  Eigen::Vector3d z1_ = Eigen::Vector3d::Zero(), z2_ = Eigen::Vector3d::Zero();
};

}  // namespace morphplan
