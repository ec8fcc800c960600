#pragma once
// The simulator's seeded random streams: seed mixing and standard normal draws.
#include <cmath>
#include <cstdint>
#include <random>

namespace morphplan {

/** SplitMix64 finaliser: turns a seed (or a seed xor a stream tag) into a well-mixed stream seed. */
inline std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/** One N(0, 1) draw: Box-Muller on the raw 64-bit draws, so a seed gives the same stream with
 *  every standard library (std::normal_distribution is implementation-defined). */
inline double standardGaussian(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  const double u2 = (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace morphplan
