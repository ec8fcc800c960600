#pragma once
// The occupancy of a voxel grid rasterised from an OctoMap, stored in cubic tiles of bytes
// (1 occupied, 0 free); tiles with no occupied voxel are not allocated, so the memory follows
// the obstacles, not the volume.
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "collision/bounded_edt.h"

namespace morphplan {

/** Occupancy bytes of a grid in tiles of 2^shift voxels per axis. */
class TiledOccupancy {
 public:
  /** Rasterises the occupied leaves of `octree` (OcTree::isNodeOccupied) into the grid of `dims`
   *  voxels whose voxel (0, 0, 0) is centred at `origin`: a voxel is occupied when an occupied
   *  leaf covers its centre or a smaller occupied leaf lies inside it. */
  TiledOccupancy(const octomap::OcTree& octree, const Eigen::Vector3d& origin, const Eigen::Vector3i& dims,
                 double resolution, int shift);

  /** Re-rasterises the voxels of `box` (inside the grid) from `octree`, exactly as the
   *  constructor does, leaving every other voxel as it is: after it the grid equals one
   *  rasterised from `octree` wherever `octree` differs from the old tree only inside `box`. */
  void rasterise(const octomap::OcTree& octree, const VoxelBox& box);
  /** Occupied voxels in the grid. */
  std::size_t occupiedCount() const { return occupied_; }
  /** Whether some voxel of `box` (inside the grid) may be occupied: false means none is. */
  bool mayBeOccupied(const VoxelBox& box) const;
  /** Copies the bytes of `box` (inside the grid) to `out`, z fastest. */
  void extract(const VoxelBox& box, std::uint8_t* out) const;
  /** 64-bit digest (XXH64) of the content (grid shape and every occupied voxel). */
  std::uint64_t digest() const;
  /** Bytes held. */
  std::size_t allocatedBytes() const;

 private:
  std::size_t tileIndex(int tx, int ty, int tz) const {
    return (static_cast<std::size_t>(tx) * tiles_.y() + ty) * tiles_.z() + tz;
  }
  std::uint8_t* tileFor(int x, int y, int z);
  void rasteriseLeaves(const octomap::OcTree& octree, const VoxelBox& box);
  Eigen::Vector3i dims_, tiles_;
  Eigen::Vector3d origin_;
  double resolution_ = 0.1;
  int shift_ = 5, edge_ = 32;
  std::size_t occupied_ = 0;
  std::vector<std::unique_ptr<std::uint8_t[]>> data_;  // per tile, edge^3 bytes or null
};

}  // namespace morphplan
