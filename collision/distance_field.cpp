// Builds the signed field: occupancy rasterised into tiles, then the two transforms, for the
// whole grid at once (small grids, and dynamicEDT3D) or tile by tile on first query (large
// grids), the tiles optionally read from and written to the cache.
#include "collision/distance_field.h"

#include <dynamicEDT3D/dynamicEDT3D.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <mutex>
#include <optional>
#include <string>

#include "collision/bounded_edt.h"
#include "collision/distance_field_lazy.h"
#include "collision/field_cache.h"
#include "collision/tiled_occupancy.h"
#include "core/errors.h"
#include "core/hash64.h"

namespace morphplan {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::size_t defaultMemoryLimit() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::size_t{8} << 30;
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) / 2;
}

std::string mebibytes(double bytes) {
  return std::to_string(static_cast<long long>(std::ceil(bytes / 1048576.0)));
}

// DynamicEDT3D owns the bool*** it is given (it deletes it with delete[]), so it is allocated
// with new[] in the layout it expects.
bool*** newGridMap(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occ, bool invert) {
  bool*** grid = new bool**[dims.x()];
  for (int x = 0; x < dims.x(); ++x) {
    grid[x] = new bool*[dims.y()];
    for (int y = 0; y < dims.y(); ++y) {
      grid[x][y] = new bool[dims.z()];
      const std::uint8_t* row = occ.data() + (static_cast<std::size_t>(x) * dims.y() + y) * dims.z();
      for (int z = 0; z < dims.z(); ++z) grid[x][y][z] = (row[z] != 0) != invert;
    }
  }
  return grid;
}

// Euclidean distance in cells from each voxel to the nearest voxel whose `occ != invert`,
// with DynamicEDT3D, saturated near maxCells; calls `store(x, y, z, cells)` for every voxel
// with occ == invert.
template <class Store>
void dynamicEdt(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occ, bool invert,
                double maxCells, Store&& store) {
  const int maxSq = static_cast<int>(std::ceil((maxCells + 1.0) * (maxCells + 1.0)));
  DynamicEDT3D edt(maxSq);
  edt.initializeMap(dims.x(), dims.y(), dims.z(), newGridMap(dims, occ, invert));
  edt.update(true);
  std::size_t index = 0;
  for (int x = 0; x < dims.x(); ++x)
    for (int y = 0; y < dims.y(); ++y)
      for (int z = 0; z < dims.z(); ++z, ++index)
        if ((occ[index] != 0) == invert) store(x, y, z, static_cast<double>(edt.getDistance(x, y, z)));
}

}  // namespace

DistanceField::DistanceField(const octomap::OcTree& octree, const Bounds& bounds, double resolution,
                             double maxDistance, EdtMethod method)
    : DistanceField(octree, bounds, resolution, [&] {
        DistanceFieldOptions o;
        o.maxDistance = maxDistance;
        o.method = method;
        return o;
      }()) {}

DistanceField::DistanceField(const octomap::OcTree& octree, const Bounds& bounds, double resolution,
                             const DistanceFieldOptions& options)
    : resolution_(resolution),
      invResolution_(1.0 / resolution),
      maxDistance_(options.maxDistance),
      lazy_(std::make_unique<Lazy>()) {
  const auto t0 = Clock::now();
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("distance field", "resolution must be positive, got " + std::to_string(resolution));
  if (!(maxDistance_ > 0.0) || !std::isfinite(maxDistance_))
    throw InputError("distance field", "max distance must be positive");
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || !(bounds.max.array() > bounds.min.array()).all())
    throw InputError("distance field", "bounds must be finite with max > min");
  const int edge = options.tileVoxels;
  if (edge < 8 || edge > 128 || (edge & (edge - 1)) != 0)
    throw InputError("distance field", "tile size must be a power of two from 8 to 128 voxels");
  shift_ = 0;
  while ((1 << shift_) < edge) ++shift_;
  mask_ = edge - 1;
  strideY_ = edge + 1;
  strideX_ = static_cast<std::ptrdiff_t>(edge + 1) * (edge + 1);

  // Voxel centres at (k + 1/2) res, one voxel of padding beyond the bounds on every side.
  Eigen::Vector3i first, last;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::floor(bounds.min[a] * invResolution_) - 1,
                 hi = std::floor(bounds.max[a] * invResolution_) + 1;
    if (hi - lo + 1 > 1e9) throw InputError("distance field", "bounds span too many voxels");
    first[a] = static_cast<int>(lo);
    last[a] = static_cast<int>(hi);
  }
  dims_ = last - first + Eigen::Vector3i::Ones();
  origin_ = (first.cast<double>().array() + 0.5).matrix() * resolution_;
  for (int a = 0; a < 3; ++a) tiles_[a] = (dims_[a] + edge - 1) >> shift_;
  tileTotal_ = static_cast<std::size_t>(tiles_.x()) * tiles_.y() * tiles_.z();

  if (options.updatable && (options.method != EdtMethod::Separable || !options.cacheDir.empty()))
    throw InputError("distance field", "an updatable field needs the separable transform and no cache");
  Lazy& z = *lazy_;
  z.method = options.method;
  z.updatable = options.updatable;
  z.capCells = static_cast<int>(std::ceil(maxDistance_ * invResolution_ + 0.5)) + 1;
  z.tileFloats = static_cast<std::size_t>(strideX_) * (edge + 1);
  const double voxels = static_cast<double>(dims_.x()) * dims_.y() * dims_.z();
  const bool whole =
      options.method == EdtMethod::DynamicEdt3d || voxels <= static_cast<double>(options.eagerVoxels);
  // Peak bytes: the tiles, plus while a whole grid is computed its occupancy bytes and the
  // transform's float buffer (separable) or DynamicEDT3D's ~28-byte cells.
  const double tileBytes =
      static_cast<double>(tileTotal_) * static_cast<double>(z.tileFloats) * sizeof(float);
  const double need =
      tileBytes + voxels + (whole ? voxels * (options.method == EdtMethod::Separable ? 4.0 : 29.0) : 0.0);
  const double limit =
      static_cast<double>(options.memoryLimitBytes ? options.memoryLimitBytes : defaultMemoryLimit());
  if (need > limit)
    throw InputError("distance field", "grid of " + std::to_string(static_cast<long long>(voxels)) +
                                           " voxels needs up to " + mebibytes(need) +
                                           " MiB, over the limit of " + mebibytes(limit) +
                                           " MiB; use a coarser resolution or smaller bounds");

  table_ = std::make_unique<std::atomic<const float*>[]>(tileTotal_);
  for (std::size_t t = 0; t < tileTotal_; ++t) table_[t].store(nullptr, std::memory_order_relaxed);
  z.owned.resize(tileTotal_);
  z.far = std::make_unique<float[]>(z.tileFloats);
  std::fill(z.far.get(), z.far.get() + z.tileFloats, static_cast<float>(maxDistance_));

  // With a content digest the cache is looked up first: a file holding every tile leaves
  // nothing to rasterise. Otherwise the key is the rasterised occupancy's digest.
  const bool cache = !options.cacheDir.empty();
  if (cache && options.contentDigest != 0) {
    const std::uint64_t gridKey[6] = {options.contentDigest,
                                      static_cast<std::uint64_t>(dims_.x()),
                                      static_cast<std::uint64_t>(dims_.y()),
                                      static_cast<std::uint64_t>(dims_.z()),
                                      static_cast<std::uint64_t>(shift_),
                                      1};  // 1: keyed by content digest
    const double tree[2] = {octree.getResolution(), octree.getOccupancyThres()};
    openCache(options.cacheDir, hash64(tree, sizeof(tree), hash64(gridKey, sizeof(gridKey))));
  }
  if (z.ready < tileTotal_ || z.updatable) {
    z.occupancy = std::make_unique<TiledOccupancy>(octree, origin_, dims_, resolution_, shift_);
    occupiedCount_ = z.occupancy->occupiedCount();
    if (cache && options.contentDigest == 0) openCache(options.cacheDir, z.occupancy->digest());
  } else {
    occupiedCount_ = static_cast<std::size_t>(z.cached->occupiedVoxels);
  }
  if (whole && z.ready < tileTotal_) computeWhole();
  if (z.ready == tileTotal_ && !z.updatable) z.occupancy.reset();  // nothing left to compute
  z.cacheShape.occupiedVoxels = occupiedCount_;
  z.seconds += secondsSince(t0);
}

DistanceField::~DistanceField() {
  if (!lazy_ || !lazy_->dirty || lazy_->cachePath.empty()) return;
  try {
    std::vector<CachedTile> tiles;
    for (std::size_t t = 0; t < tileTotal_; ++t) {
      const float* v = table_[t].load(std::memory_order_acquire);
      if (!v) continue;
      tiles.push_back({static_cast<std::uint32_t>(t), v == lazy_->far.get() ? nullptr : v});
    }
    writeFieldCache(lazy_->cachePath, lazy_->cacheShape, tiles);
  } catch (const std::exception& e) {
    std::cerr << "warning: cache " << lazy_->cachePath << ": " << e.what() << "; field not cached\n";
  }
}

void DistanceField::openCache(const std::string& dir, std::uint64_t contentKey) {
  Lazy& z = *lazy_;
  // The key covers everything the values depend on: the occupancy (`contentKey`), grid
  // placement, parameters.
  const double params[5] = {resolution_, origin_.x(), origin_.y(), origin_.z(), maxDistance_};
  std::uint64_t key = hash64(params, sizeof(params), contentKey);
  const std::int64_t more[3] = {static_cast<std::int64_t>(z.method), 1 << shift_,
                                static_cast<std::int64_t>(kFieldCacheFormatVersion)};
  key = hash64(more, sizeof(more), key);
  z.cacheShape = {key, z.tileFloats, tileTotal_};
  z.cachePath = fieldCachePath(dir, key);
  z.cached = readFieldCache(z.cachePath, z.cacheShape);
  if (!z.cached) return;
  for (const CachedTile& tile : z.cached->tiles) {
    if (table_[tile.index].load(std::memory_order_relaxed)) continue;
    table_[tile.index].store(tile.values ? tile.values : z.far.get(), std::memory_order_release);
    ++z.ready;
  }
}

void DistanceField::computeWhole() {
  Lazy& z = *lazy_;
  for (std::size_t t = 0; t < tileTotal_; ++t) {
    if (table_[t].load(std::memory_order_relaxed)) continue;
    z.owned[t].reset(new float[z.tileFloats]);  // filled next
    std::fill(z.owned[t].get(), z.owned[t].get() + z.tileFloats, static_cast<float>(maxDistance_));
  }
  // Every voxel is written to its own tile and, on a tile's low face, to the apron of the
  // tiles below (up to 8 copies at a corner): the incremental update's store.
  const auto store = [this](int x, int y, int zz, float value) { storeUpdated(x, y, zz, value); };
  if (occupiedCount_ > 0) {
    VoxelBox all;
    all.dims = dims_;
    std::vector<std::uint8_t> occ(all.count());
    z.occupancy->extract(all, occ.data());
    const double res = resolution_, maxD = maxDistance_;
    if (z.method == EdtMethod::DynamicEdt3d) {
      const double maxCells = maxDistance_ * invResolution_ + 0.5;
      dynamicEdt(dims_, occ, false, maxCells, [&](int x, int y, int zz, double cells) {
        store(x, y, zz, storedValue(cells * cells, res, maxD, false));
      });
      dynamicEdt(dims_, occ, true, maxCells, [&](int x, int y, int zz, double cells) {
        store(x, y, zz, storedValue(cells * cells, res, maxD, true));
      });
    } else {
      for (const std::uint8_t target : {std::uint8_t{1}, std::uint8_t{0}}) {
        const bool inside = target == 0;  // distances of occupied voxels to free ones
        z.edt.run(occ.data(), dims_, target, all, z.capCells, [&](int y, int zz, const double* sq) {
          const std::uint8_t* o = occ.data() + static_cast<std::size_t>(y) * dims_.z() + zz;
          const std::size_t sx = static_cast<std::size_t>(dims_.y()) * dims_.z();
          // Voxels off every tile's low face in y and z have one home per x tile: write those
          // straight into the tile, the rest through `store` (aprons).
          const bool single = ((y & mask_) != 0 || y == 0) && ((zz & mask_) != 0 || zz == 0);
          const std::ptrdiff_t yz = (y & mask_) * strideY_ + (zz & mask_);
          const std::size_t tyz = static_cast<std::size_t>(y >> shift_) * tiles_.z() + (zz >> shift_);
          for (int x = 0; x < dims_.x(); ++x) {
            if ((o[x * sx] != 0) != inside) continue;
            const float v = storedValue(sq[x], res, maxD, inside);
            float* tile =
                single && (x & mask_) != 0
                    ? z.owned[static_cast<std::size_t>(x >> shift_) * tiles_.y() * tiles_.z() + tyz].get()
                    : nullptr;
            if (tile)
              tile[(x & mask_) * strideX_ + yz] = v;
            else
              store(x, y, zz, v);
          }
        });
      }
    }
  }
  for (std::size_t t = 0; t < tileTotal_; ++t)
    if (z.owned[t]) publish(t);
}

void DistanceField::publish(std::size_t t) const {
  Lazy& z = *lazy_;
  float* v = z.owned[t].get();
  const float far = static_cast<float>(maxDistance_);
  if (std::all_of(v, v + z.tileFloats, [far](float x) { return x == far; })) {
    z.owned[t].reset();
    v = z.far.get();
  }
  table_[t].store(v, std::memory_order_release);
  ++z.ready;
  z.dirty = true;
}

const float* DistanceField::computeTile(std::size_t t) const {
  Lazy& z = *lazy_;
  std::lock_guard<std::mutex> lock(z.mutex);
  if (const float* done = table_[t].load(std::memory_order_acquire)) return done;  // another thread did it
  const auto t0 = Clock::now();
  const int edge = 1 << shift_;
  const Eigen::Vector3i tc(static_cast<int>(t / (static_cast<std::size_t>(tiles_.y()) * tiles_.z())),
                           static_cast<int>(t / tiles_.z() % tiles_.y()), static_cast<int>(t % tiles_.z()));
  // The tile with its apron, and the window: the tile plus the halo, both clipped to the grid.
  VoxelBox box, window;
  box.lo = tc * edge;
  box.dims = (box.lo + Eigen::Vector3i::Constant(edge + 1)).cwiseMin(dims_) - box.lo;
  window.lo = (box.lo - Eigen::Vector3i::Constant(z.capCells)).cwiseMax(0);
  window.dims = (box.lo + box.dims + Eigen::Vector3i::Constant(z.capCells)).cwiseMin(dims_) - window.lo;
  z.owned[t].reset(new float[z.tileFloats]);  // filled next
  float* values = z.owned[t].get();
  std::fill(values, values + z.tileFloats, static_cast<float>(maxDistance_));
  if (z.occupancy->mayBeOccupied(window)) {
    z.window.resize(window.count());
    z.occupancy->extract(window, z.window.data());
    VoxelBox out = box;
    out.lo = box.lo - window.lo;
    const double res = resolution_, maxD = maxDistance_;
    const std::size_t wsx = static_cast<std::size_t>(window.dims.y()) * window.dims.z();
    for (const std::uint8_t target : {std::uint8_t{1}, std::uint8_t{0}}) {
      const bool inside = target == 0;
      z.edt.run(z.window.data(), window.dims, target, out, z.capCells, [&](int y, int zz, const double* sq) {
        const std::uint8_t* o = z.window.data() + static_cast<std::size_t>(y) * window.dims.z() + zz;
        float* dst = values + (y - out.lo.y()) * strideY_ + (zz - out.lo.z());
        for (int x = out.lo.x(); x < out.lo.x() + out.dims.x(); ++x)
          if ((o[x * wsx] != 0) == inside)
            dst[(x - out.lo.x()) * strideX_] = storedValue(sq[x], res, maxD, inside);
      });
    }
  }
  publish(t);
  if (z.ready == tileTotal_ && !z.updatable) z.occupancy.reset();
  z.seconds += secondsSince(t0);
  return table_[t].load(std::memory_order_relaxed);
}

float DistanceField::maxVoxelDistance(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const {
  float top = -std::numeric_limits<float>::infinity();
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int zz = lo.z(); zz <= hi.z();) {
        // One run of z inside a tile at a time.
        const int end = std::min(hi.z(), (zz | mask_));
        const float* v = cell(x, y, zz);
        for (int k = 0; k <= end - zz; ++k) top = std::max(top, v[k]);
        zz = end + 1;
      }
  return top;
}

double DistanceField::buildTimeS() const {
  std::lock_guard<std::mutex> lock(lazy_->mutex);
  return lazy_->seconds;
}

std::size_t DistanceField::tilesReady() const {
  std::lock_guard<std::mutex> lock(lazy_->mutex);
  return lazy_->ready;
}

std::size_t DistanceField::allocatedBytes() const {
  std::lock_guard<std::mutex> lock(lazy_->mutex);
  const Lazy& z = *lazy_;
  std::size_t bytes = tileTotal_ * (sizeof(table_[0]) + sizeof(z.owned[0])) + z.tileFloats * sizeof(float);
  for (const auto& t : z.owned)
    if (t) bytes += z.tileFloats * sizeof(float);
  if (z.occupancy) bytes += z.occupancy->allocatedBytes();
  if (z.cached) bytes += z.cached->bytes;
  return bytes;
}

std::shared_ptr<const DistanceField> DistanceField::fromScene(const Scene& scene,
                                                              const DistanceFieldOptions& options) {
  if (!scene.octree)
    throw InputError(scene.sourcePath.empty() ? "scene" : scene.sourcePath, "scene has no octree");
  if (options.contentDigest != 0 || scene.mapDigest == 0 || scene.mapDigestTree != scene.octree.get())
    return std::make_shared<const DistanceField>(*scene.octree, scene.bounds, scene.resolution, options);
  DistanceFieldOptions keyed = options;  // the octree is still the map file's: key by its bytes
  keyed.contentDigest = scene.mapDigest;
  return std::make_shared<const DistanceField>(*scene.octree, scene.bounds, scene.resolution, keyed);
}

std::shared_ptr<const DistanceField> DistanceField::fromScene(const Scene& scene, double maxDistance,
                                                              EdtMethod method) {
  DistanceFieldOptions options;
  options.maxDistance = maxDistance;
  options.method = method;
  return fromScene(scene, options);
}

}  // namespace morphplan
