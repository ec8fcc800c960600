#pragma once
// Dense signed distance field over the scene bounds from two unsigned Euclidean transforms
// (free space, and the inverted occupancy for the distance inside obstacles), computed with
// an exact separable transform or with dynamicEDT3D (EdtMethod). Queries are trilinear with
// an analytic gradient; they are the hot loop of the search and the optimizer.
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
#include <cmath>
#include <memory>
#include <vector>

#include "core/scene.h"

namespace morphplan {

/** How the two unsigned transforms are computed. */
enum class EdtMethod {
  /** Exact separable transform (lower envelope of parabolas, three 1-D passes): exact
   *  distances between voxel centres, O(voxels). The default: several times faster. */
  Separable,
  /** DynamicEDT3D (OctoMap's incremental transform). Distances are propagated, so they are
   *  exact but for rare small overestimates. The default (the dependency the design names). */
  DynamicEdt3d,
};

/** Largest outward rounding of the trilinear field at a convex obstacle corner, in voxels: the
 *  zero crossing of the interpolant lies up to this far outside the corner of the occupied
 *  voxels (see above), so a trajectory that keeps a margin on the field can still touch a corner. */
inline constexpr double kCornerRoundingVoxels = 0.62;

/** Signed Euclidean distance to the nearest occupied voxel (negative inside obstacles). */
class DistanceField {
 public:
  /** Builds the field over `bounds` (padded by one voxel) at `resolution`; distances saturate
   *  at maxDistance. Outside the bounds counts as free space at maxDistance. InputError on a
   *  non-positive resolution or maxDistance, empty bounds or a grid over 60 M voxels. */
  DistanceField(const octomap::OcTree& octree, const Bounds& bounds, double resolution,
                double maxDistance = 2.0, EdtMethod method = EdtMethod::DynamicEdt3d);
  /** Builds from a scene at the scene's resolution. */
  static std::shared_ptr<const DistanceField> fromScene(const Scene& scene, double maxDistance = 2.0,
                                                        EdtMethod method = EdtMethod::DynamicEdt3d);

  /** Interpolated signed distance at p, m. */
  double distance(const Eigen::Vector3d& p) const;
  /** Interpolated signed distance and its gradient d/dp. */
  double distance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const;
  /** Distance stored at a voxel centre (no interpolation); maxDistance outside the grid. */
  double voxelDistance(int ix, int iy, int iz) const {
    if (ix < 0 || iy < 0 || iz < 0 || ix >= dims_.x() || iy >= dims_.y() || iz >= dims_.z())
      return maxDistance_;
    return data_[voxelIndex(ix, iy, iz)];
  }
  /** Storage index of voxel (ix, iy, iz), z fastest; the caller keeps it inside the grid. */
  std::size_t voxelIndex(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(ix) * dims_.y() + iy) * dims_.z() + iz;
  }
  /** The stored voxel distances (see voxelIndex), for loops over whole voxel boxes. */
  const float* voxelData() const { return data_.data(); }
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

 private:
  double resolution_ = 0.1, invResolution_ = 10.0, maxDistance_ = 2.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::size_t occupiedCount_ = 0;
  std::vector<float> data_;  // z fastest: index (ix * ny + iy) * nz + iz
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
  const std::ptrdiff_t sy = dims_.z(), sx = static_cast<std::ptrdiff_t>(dims_.y()) * dims_.z();
  const float* b = data_.data() + ix * sx + iy * sy + iz;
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
  const std::ptrdiff_t sy = dims_.z(), sx = static_cast<std::ptrdiff_t>(dims_.y()) * dims_.z();
  const float* b = data_.data() + ix * sx + iy * sy + iz;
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
