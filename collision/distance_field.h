#pragma once
// Signed distance field over the scene bounds from two unsigned Euclidean transforms
// (free space, and the inverted occupancy for the distance inside obstacles), computed with
// an exact separable transform or with dynamicEDT3D (EdtMethod). Queries are trilinear with
// an analytic gradient; they are the hot loop of the search and the optimizer.
//
// Storage is tiled: cubes of tileVoxels^3 voxels, each stored with one extra voxel layer on its
// high sides, so the eight corners of any interpolation cell lie in one tile. A small grid is
// computed whole at construction; a large one tile by tile when a query first touches the
// tile, from the occupancy of the tile plus a halo of the saturation distance, which gives the
// same bits as the whole-grid transform (values beyond the saturation distance are never
// needed). Tiles far from every obstacle share one constant tile. Computed tiles can be kept
// in a content-addressed cache folder (collision/field_cache.h).
//
// Conventions. The grid is aligned with OctoMap's voxel grid (voxel centres at (k + 1/2) res),
// so at the octree's own resolution every field voxel is exactly one octree voxel. A field
// voxel is occupied when an occupied octree leaf (OcTree::isNodeOccupied, i.e. the tree's
// occupancy threshold) covers its centre, or when a smaller occupied leaf lies inside it.
// Unknown space is free. Two Euclidean transforms between voxel centres are taken:
// d_out (free voxel to the nearest occupied one) and d_in (occupied voxel to
// the nearest free one, the transform of the inverted occupancy). The stored value is
//   free voxel:      d_out - res/2        occupied voxel:  -(d_in - res/2)
// so the field is +res/2 and -res/2 on the two sides of an obstacle face and its trilinear
// interpolant crosses zero on the faces of the occupied voxels (the boxes FCL collides
// with), up to the rounding of convex edges (+0.35 res) and corners (+0.62 res) that any
// trilinear interpolation of voxel-centre values has. Values saturate at +-maxDistance.
// Inside an obstacle only one or two voxels thick the field is flat (every voxel is one
// voxel from free space), so its gradient there is zero: penalties must act before contact.
#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "collision/bounded_edt.h"
#include "core/scene.h"

namespace morphplan {

/** How the two unsigned transforms are computed. */
enum class EdtMethod {
  /** Exact separable transform (lower envelope of parabolas, three 1-D passes), bounded at the
   *  saturation distance: exact distances between voxel centres. The default: several times
   *  faster, and the only method that can be computed tile by tile. */
  Separable,
  /** DynamicEDT3D (OctoMap's incremental transform). Distances are propagated, so they are
   *  exact but for rare small overestimates. Always computed for the whole grid. */
  DynamicEdt3d,
};

/** Largest outward rounding of the trilinear field at a convex obstacle corner, in voxels: the
 *  zero crossing of the interpolant lies up to this far outside the corner of the occupied
 *  voxels (see above), so a trajectory that keeps a margin on the field can still touch a corner. */
inline constexpr double kCornerRoundingVoxels = 0.62;

/** How a field is built. */
struct DistanceFieldOptions {
  /** Saturation distance, m. */
  double maxDistance = 2.0;
  /** Transform. */
  EdtMethod method = EdtMethod::Separable;
  /** Tile edge, voxels (a power of two, 8 to 128). */
  int tileVoxels = 32;
  /** Grids of up to this many voxels are computed whole at construction, larger ones tile by
   *  tile on first query (separable only; dynamicEDT3D is always whole). */
  std::int64_t eagerVoxels = 8'000'000;
  /** Memory the field may need at most, bytes (whole grid while it is computed, or every
   *  tile); 0: half the physical memory. */
  std::size_t memoryLimitBytes = 0;
  /** Cache folder (collision/field_cache.h); empty: no cache. */
  std::string cacheDir;
  /** A digest standing for the octree's whole content (Scene::mapDigest: XXH64 of the map file
   *  it was read from, unchanged since), or 0. Non-zero: the cache key uses it (with the grid,
   *  the tree's resolution and occupancy threshold) instead of a digest of the rasterised
   *  occupancy, so a cache file holding every tile spares rasterising the map at all. */
  std::uint64_t contentDigest = 0;
  /** Allow DistanceField::update (keeps the occupancy for good; separable only, no cache). */
  bool updatable = false;
};

/** Signed Euclidean distance to the nearest occupied voxel (negative inside obstacles).
 *  Thread-safe: queries from several threads may compute tiles concurrently. */
class DistanceField {
 public:
  /** Builds the field over `bounds` (padded by one voxel) at `resolution`; distances saturate
   *  at options.maxDistance. Outside the bounds counts as free space at maxDistance. InputError
   *  on a non-positive resolution or maxDistance, empty bounds, a bad tile size, or a grid whose
   *  memory need exceeds the limit. */
  DistanceField(const octomap::OcTree& octree, const Bounds& bounds, double resolution,
                const DistanceFieldOptions& options);
  /** Same with default options but the saturation distance and the method. */
  DistanceField(const octomap::OcTree& octree, const Bounds& bounds, double resolution,
                double maxDistance = 2.0, EdtMethod method = EdtMethod::Separable);
  /** Writes newly computed tiles to the cache, if any (a failure is a warning). */
  ~DistanceField();
  DistanceField(const DistanceField&) = delete;
  DistanceField& operator=(const DistanceField&) = delete;
  /** Builds from a scene at the scene's resolution. */
  static std::shared_ptr<const DistanceField> fromScene(const Scene& scene,
                                                        const DistanceFieldOptions& options);
  /** Same with default options but the saturation distance and the method. */
  static std::shared_ptr<const DistanceField> fromScene(const Scene& scene, double maxDistance = 2.0,
                                                        EdtMethod method = EdtMethod::Separable);

  /** Incremental update after the map changed: `octree` must differ from the tree the field
   *  was built from (or last updated from) only in the voxels of `changed` (grid voxel
   *  indices; clipped to the grid). Re-rasterises those voxels and recomputes the values of
   *  every voxel within the saturation distance of them (the only ones a change there can
   *  reach), in every computed tile and apron; lazy tiles not yet computed stay lazy. The
   *  result equals a field built from `octree` bit for bit. Needs options.updatable
   *  (std::logic_error otherwise). Not thread-safe: no query may run during the update, and
   *  no reader may keep pointers into the field's values across it. Returns the number of
   *  voxels whose values were recomputed. */
  std::size_t update(const octomap::OcTree& octree, const VoxelBox& changed);
  /** Grid voxel holding p (may lie outside the grid). */
  Eigen::Vector3i voxelIndex(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d f = (p - origin_) * invResolution_;
    return Eigen::Vector3i(static_cast<int>(std::floor(f.x() + 0.5)),
                           static_cast<int>(std::floor(f.y() + 0.5)),
                           static_cast<int>(std::floor(f.z() + 0.5)));
  }

  /** Interpolated signed distance at p, m. */
  double distance(const Eigen::Vector3d& p) const;
  /** Interpolated signed distance and its gradient d/dp. */
  double distance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const;
  /** Distance stored at a voxel centre (no interpolation); maxDistance outside the grid. */
  double voxelDistance(int ix, int iy, int iz) const {
    if (ix < 0 || iy < 0 || iz < 0 || ix >= dims_.x() || iy >= dims_.y() || iz >= dims_.z())
      return maxDistance_;
    return *cell(ix, iy, iz);
  }
  /** Largest stored distance over the voxel box [lo, hi] (inclusive, inside the grid). */
  float maxVoxelDistance(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const;
  /** Centre of voxel (ix, iy, iz). */
  Eigen::Vector3d voxelCentre(int ix, int iy, int iz) const {
    return origin_ + resolution_ * Eigen::Vector3d(ix, iy, iz);
  }
  /** True when p lies where the field interpolates (between the outermost voxel centres). */
  bool interpolates(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d f = (p - origin_) * invResolution_;
    return f.x() >= 0.0 && f.y() >= 0.0 && f.z() >= 0.0 && f.x() < dims_.x() - 1 && f.y() < dims_.y() - 1 &&
           f.z() < dims_.z() - 1;
  }
  /** Whether voxel (ix, iy, iz) was occupied in the input (stored value < 0). */
  bool voxelOccupied(int ix, int iy, int iz) const { return voxelDistance(ix, iy, iz) < 0.0; }
  /** Number of occupied voxels in the grid. */
  std::size_t occupiedVoxelCount() const { return occupiedCount_; }

  /** Grid resolution, m. */
  double resolution() const { return resolution_; }
  /** Grid origin (centre of voxel 0,0,0). */
  const Eigen::Vector3d& origin() const { return origin_; }
  /** Number of voxels per axis. */
  const Eigen::Vector3i& dimensions() const { return dims_; }
  /** Saturation distance, m. */
  double maxDistance() const { return maxDistance_; }
  /** Wall time spent producing field values so far (rasterising, transforms of the whole grid
   *  and of lazy tiles, cache reads), s. */
  double buildTimeS() const;
  /** Bytes held now (tiles, occupancy, tables). */
  std::size_t allocatedBytes() const;
  /** Tiles computed or read so far, and tiles in the grid. */
  std::size_t tilesReady() const;
  /** Number of tiles of the grid. */
  std::size_t tileCount() const { return tileTotal_; }

 private:
  struct Lazy;
  // The tile holding voxel (ix, iy, iz) inside the grid, computed on first use, and the
  // address of the voxel's value in it.
  const float* cell(int ix, int iy, int iz) const {
    const std::size_t t =
        (static_cast<std::size_t>(ix >> shift_) * tiles_.y() + static_cast<std::size_t>(iy >> shift_)) *
            tiles_.z() +
        static_cast<std::size_t>(iz >> shift_);
    const float* tile = table_[t].load(std::memory_order_acquire);
    if (__builtin_expect(tile == nullptr, 0)) tile = computeTile(t);
    return tile + ((ix & mask_) * strideX_ + (iy & mask_) * strideY_ + (iz & mask_));
  }
  const float* computeTile(std::size_t t) const;
  void openCache(const std::string& dir, std::uint64_t contentKey);
  void computeWhole();
  void publish(std::size_t t) const;
  void storeUpdated(int x, int y, int z, float value);

  double resolution_ = 0.1, invResolution_ = 10.0, maxDistance_ = 2.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero(), tiles_ = Eigen::Vector3i::Zero();
  int shift_ = 5, mask_ = 31;
  std::ptrdiff_t strideY_ = 33, strideX_ = 33 * 33;  // inside a tile of (edge + 1)^3 values
  std::size_t tileTotal_ = 0, occupiedCount_ = 0;
  std::unique_ptr<std::atomic<const float*>[]> table_;  // per tile; null until computed
  std::unique_ptr<Lazy> lazy_;                          // what computing and caching tiles needs
};

/** Shared ownership of a built field. */
using DistanceFieldPtr = std::shared_ptr<const DistanceField>;

// The queries are inline: they are called tens of millions of times per plan.
inline double DistanceField::distance(const Eigen::Vector3d& p) const {
  const double fx = (p.x() - origin_.x()) * invResolution_;
  const double fy = (p.y() - origin_.y()) * invResolution_;
  const double fz = (p.z() - origin_.z()) * invResolution_;
  // Written so that NaN fails the test too.
  if (!(fx >= 0.0 && fy >= 0.0 && fz >= 0.0 && fx < dims_.x() - 1 && fy < dims_.y() - 1 &&
        fz < dims_.z() - 1))
    return maxDistance_;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy), iz = static_cast<int>(fz);
  const double tx = fx - ix, ty = fy - iy, tz = fz - iz;
  const std::ptrdiff_t sy = strideY_, sx = strideX_;
  const float* b = cell(ix, iy, iz);
  const double v000 = b[0], v001 = b[1], v010 = b[sy], v011 = b[sy + 1];
  const double v100 = b[sx], v101 = b[sx + 1], v110 = b[sx + sy], v111 = b[sx + sy + 1];
  // Same operations as the gradient version, so both return the same value.
  const double c00 = v000 + tz * (v001 - v000), c01 = v010 + tz * (v011 - v010);
  const double c10 = v100 + tz * (v101 - v100), c11 = v110 + tz * (v111 - v110);
  const double c0 = c00 + ty * (c01 - c00);
  const double c1 = c10 + ty * (c11 - c10);
  return c0 + tx * (c1 - c0);
}

inline double DistanceField::distance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const {
  const double fx = (p.x() - origin_.x()) * invResolution_;
  const double fy = (p.y() - origin_.y()) * invResolution_;
  const double fz = (p.z() - origin_.z()) * invResolution_;
  if (!(fx >= 0.0 && fy >= 0.0 && fz >= 0.0 && fx < dims_.x() - 1 && fy < dims_.y() - 1 &&
        fz < dims_.z() - 1)) {
    gradient.setZero();
    return maxDistance_;
  }
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy), iz = static_cast<int>(fz);
  const double tx = fx - ix, ty = fy - iy, tz = fz - iz;
  const std::ptrdiff_t sy = strideY_, sx = strideX_;
  const float* b = cell(ix, iy, iz);
  const double v000 = b[0], v001 = b[1], v010 = b[sy], v011 = b[sy + 1];
  const double v100 = b[sx], v101 = b[sx + 1], v110 = b[sx + sy], v111 = b[sx + sy + 1];
  // Along z first; the gradient is that of this interpolant (exact, piecewise smooth).
  const double e00 = v001 - v000, e01 = v011 - v010, e10 = v101 - v100, e11 = v111 - v110;
  const double c00 = v000 + tz * e00, c01 = v010 + tz * e01;
  const double c10 = v100 + tz * e10, c11 = v110 + tz * e11;
  const double c0 = c00 + ty * (c01 - c00);
  const double c1 = c10 + ty * (c11 - c10);
  const double e0 = e00 + ty * (e01 - e00);
  const double e1 = e10 + ty * (e11 - e10);
  gradient.x() = (c1 - c0) * invResolution_;
  gradient.y() = ((c01 - c00) + tx * ((c11 - c10) - (c01 - c00))) * invResolution_;
  gradient.z() = (e0 + tx * (e1 - e0)) * invResolution_;
  return c0 + tx * (c1 - c0);
}

}  // namespace morphplan
