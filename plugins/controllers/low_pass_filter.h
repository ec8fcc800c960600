#pragma once
// Second-order Butterworth low-pass filter (bilinear transform with pre-warping), per component.
// The enhanced controller filters the acceleration, the angular acceleration and the rotor
// thrust estimates with matching filters so that the INDI and force-estimate increments compare
// signals of the same delay.
#include <Eigen/Core>
#include <array>

namespace morphplan {

/** Biquad coefficients b0..b2, a1, a2 (a0 = 1). */
struct BiquadCoefficients {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

/** Butterworth coefficients for cut-off `cutoffHz` at sample rate `sampleHz`; InputError unless
 *  0 < cutoff < sample / 2. */
BiquadCoefficients butterworthLowPass(double cutoffHz, double sampleHz);

/** Filters an N-vector signal; the first sample initialises the state (no start-up transient). */
template <int N>
class LowPassFilter {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  LowPassFilter() = default;
  LowPassFilter(double cutoffHz, double sampleHz) : c_(butterworthLowPass(cutoffHz, sampleHz)) {}
  /** Forgets the history. */
  void reset() { started_ = false; }
  /** Feeds one sample, returns the filtered value. */
  const Vector& update(const Vector& x) {
    if (!started_) {
      x1_ = x2_ = y1_ = y2_ = y_ = x;
      started_ = true;
      return y_;
    }
    y_ = c_.b0 * x + c_.b1 * x1_ + c_.b2 * x2_ - c_.a1 * y1_ - c_.a2 * y2_;
    x2_ = x1_;
    x1_ = x;
    y2_ = y1_;
    y1_ = y_;
    return y_;
  }
  /** Last output. */
  const Vector& value() const { return y_; }

 private:
  BiquadCoefficients c_;
  bool started_ = false;
  Vector x1_ = Vector::Zero(), x2_ = Vector::Zero(), y1_ = Vector::Zero(), y2_ = Vector::Zero(),
         y_ = Vector::Zero();
};

}  // namespace morphplan
