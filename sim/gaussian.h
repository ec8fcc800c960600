#pragma once
// Standard normal draws for the simulator's seeded streams.
#include <cmath>
#include <random>

namespace morphplan {

/** One N(0, 1) draw: Box-Muller on the raw 64-bit draws, so a seed gives the same stream with
 *  every standard library (std::normal_distribution is implementation-defined). */
inline double standardGaussian(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  const double u2 = (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace morphplan
