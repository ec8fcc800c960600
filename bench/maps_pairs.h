#pragma once
// The start/goal pairs of `bench maps`: seeded, free, far enough apart.
#include <cstdint>
#include <string>
#include <vector>

#include "bench/maps_bench.h"
#include "collision/distance_field.h"
#include "core/scene.h"

namespace morphplan {

/** How the pairs are drawn. */
struct PairSampling {
  std::size_t count = 20;
  std::uint64_t seed = 1;
  /** Least |goal - start|, m. */
  double minDistanceM = 2.0;
  /** Least field distance of start and goal to the nearest occupied voxel, m; the box drawn
   *  from is the bounds shrunk by it (so the body fits inside them too). */
  double clearanceM = 0.261;
};

/** Pair i is drawn from a generator seeded with (seed, i) alone, so the first k pairs are the
 *  same for any count >= k: a point is uniform in the shrunk bounds, its field distance must be
 *  >= clearanceM, and on a map that records free space (a sensor map: some free leaf) it must
 *  lie in known free space; the goal is drawn until it is also >= minDistanceM from the start.
 *  `draws` returns the points drawn. InputError naming `where` (the map) when the shrunk bounds
 *  are empty or the pairs do not come within 200 draws per pair plus 10 000. */
std::vector<MapsBenchPair> sampleFreePairs(const Scene& scene, const DistanceField& field,
                                           const PairSampling& sampling, const std::string& where,
                                           std::size_t& draws);

}  // namespace morphplan
