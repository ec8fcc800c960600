#include "sim/biquad.h"

#include <cmath>
#include <complex>

namespace morphplan {

Biquad::Biquad(double b0, double b1, double b2, double a0, double a1, double a2, double sampleRateHz)
    : b0_(b0 / a0), b1_(b1 / a0), b2_(b2 / a0), a1_(a1 / a0), a2_(a2 / a0), fs_(sampleRateHz) {}

Biquad Biquad::bandPass(double centreHz, double bandwidthHz, double sampleRateHz) {
  const double w0 = 2.0 * M_PI * centreHz / sampleRateHz;
  const double alpha = std::sin(w0) * bandwidthHz / (2.0 * centreHz);  // sin(w0) / (2 Q), Q = f0 / B
  return Biquad(alpha, 0.0, -alpha, 1.0 + alpha, -2.0 * std::cos(w0), 1.0 - alpha, sampleRateHz);
}

Biquad Biquad::lowPass(double cutoffHz, double sampleRateHz) {
  const double w0 = 2.0 * M_PI * cutoffHz / sampleRateHz;
  const double alpha = std::sin(w0) / std::sqrt(2.0);  // Q = 1 / sqrt(2): Butterworth
  const double c = std::cos(w0);
  return Biquad(0.5 * (1.0 - c), 1.0 - c, 0.5 * (1.0 - c), 1.0 + alpha, -2.0 * c, 1.0 - alpha, sampleRateHz);
}

Eigen::Vector3d Biquad::update(const Eigen::Vector3d& x) {
  const Eigen::Vector3d y = b0_ * x + z1_;
  z1_ = b1_ * x - a1_ * y + z2_;
  z2_ = b2_ * x - a2_ * y;
  return y;
}

void Biquad::clear() {
  z1_.setZero();
  z2_.setZero();
}

double Biquad::whiteNoiseGain(std::vector<Biquad> cascade) {
  // The poles are inside the unit circle, so the impulse response decays geometrically; sum it
  // until the tail is negligible.
  for (Biquad& f : cascade) f.clear();
  double energy = 0.0;
  Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  for (int n = 0; n < 1000000; ++n) {
    for (Biquad& f : cascade) x = f.update(x);
    energy += x.x() * x.x();
    x.setZero();
    double state = 0.0;
    for (const Biquad& f : cascade) state += f.z1_.norm() + f.z2_.norm();
    if (n > 16 && state < 1e-15 * std::sqrt(energy)) break;
  }
  return std::sqrt(energy);
}

double Biquad::gainAt(double frequencyHz) const {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * M_PI * frequencyHz / fs_);  // z^-1
  const std::complex<double> num = b0_ + b1_ * z1 + b2_ * z1 * z1;
  const std::complex<double> den = 1.0 + a1_ * z1 + a2_ * z1 * z1;
  return std::abs(num / den);
}

}  // namespace morphplan
