#pragma once
// Internal to collision/distance_field*.cpp: what computing, caching and updating the tiles of
// a DistanceField needs. Not part of the public interface.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "collision/bounded_edt.h"
#include "collision/distance_field.h"
#include "collision/field_cache.h"
#include "collision/tiled_occupancy.h"

namespace morphplan {

struct DistanceField::Lazy {
  std::mutex mutex;
  std::unique_ptr<TiledOccupancy> occupancy;    // kept while tiles remain to be computed
  std::vector<std::unique_ptr<float[]>> owned;  // per tile: values computed here
  std::unique_ptr<float[]> far;                 // the shared tile at maxDistance everywhere
  std::optional<CachedTiles> cached;            // tiles read from the cache file
  BoundedEdt edt;
  std::vector<std::uint8_t> window;
  EdtMethod method = EdtMethod::Separable;
  int capCells = 0;            // distances beyond this many cells saturate: the tile halo
  std::size_t tileFloats = 0;  // (edge + 1)^3
  std::size_t ready = 0;       // tiles with values
  double seconds = 0.0;        // producing values
  bool dirty = false;          // tiles computed that the cache file lacks
  FieldCacheShape cacheShape;
  std::string cachePath;   // empty: no cache
  bool updatable = false;  // DistanceField::update allowed: the occupancy is kept for good
};

// Converts squared cell distances to stored values: free voxels get +(d - 1/2) res, occupied
// ones -(d - 1/2) res, both saturated at maxDistance.
inline float storedValue(double squaredCells, double res, double maxD, bool inside) {
  const double v = std::min(maxD, (std::sqrt(squaredCells) - 0.5) * res);
  return static_cast<float>(inside ? -v : v);
}

}  // namespace morphplan
