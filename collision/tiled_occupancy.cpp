// Rasterising occupied leaves into occupancy tiles.
#include "collision/tiled_occupancy.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/hash64.h"

namespace morphplan {

TiledOccupancy::TiledOccupancy(const octomap::OcTree& octree, const Eigen::Vector3d& origin,
                               const Eigen::Vector3i& dims, double resolution, int shift)
    : dims_(dims), origin_(origin), resolution_(resolution), shift_(shift), edge_(1 << shift) {
  for (int a = 0; a < 3; ++a) tiles_[a] = (dims_[a] + edge_ - 1) >> shift_;
  data_.resize(static_cast<std::size_t>(tiles_.x()) * tiles_.y() * tiles_.z());
  VoxelBox all;
  all.dims = dims_;
  rasteriseLeaves(octree, all);
}

void TiledOccupancy::rasterise(const octomap::OcTree& octree, const VoxelBox& box) {
  const int m = edge_ - 1;
  const Eigen::Vector3i a = box.lo, b = box.lo + box.dims;  // b exclusive
  for (int x = a.x(); x < b.x(); ++x)
    for (int y = a.y(); y < b.y(); ++y)
      for (int z = a.z(); z < b.z(); ++z) {
        const std::unique_ptr<std::uint8_t[]>& t = data_[tileIndex(x >> shift_, y >> shift_, z >> shift_)];
        if (!t) {
          z |= m;  // an unallocated tile holds no occupied voxel: skip its run of z
          continue;
        }
        std::uint8_t& v = t[((x & m) * edge_ + (y & m)) * edge_ + (z & m)];
        occupied_ -= v;
        v = 0;
      }
  rasteriseLeaves(octree, box);
}

// Voxels of `box` covered by an occupied leaf (centre inside the leaf, or the leaf inside the
// voxel) become occupied; the rest are left as they are.
void TiledOccupancy::rasteriseLeaves(const octomap::OcTree& octree, const VoxelBox& box) {
  const double inv = 1.0 / resolution_;
  const Eigen::Vector3d lo = origin_ + (box.lo.cast<double>().array() - 0.5).matrix() * resolution_;
  const Eigen::Vector3d hi = lo + box.dims.cast<double>() * resolution_;
  const Eigen::Vector3i last = box.lo + box.dims - Eigen::Vector3i::Ones();
  const octomap::point3d bbxMin(lo.x(), lo.y(), lo.z()), bbxMax(hi.x(), hi.y(), hi.z());
  for (auto it = octree.begin_leafs_bbx(bbxMin, bbxMax), end = octree.end_leafs_bbx(); it != end; ++it) {
    if (!octree.isNodeOccupied(*it)) continue;
    const double half = 0.5 * it.getSize();
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    Eigen::Vector3i a, b;
    for (int k = 0; k < 3; ++k) {
      // Voxel centres inside [c - half, c + half) in grid units.
      a[k] = static_cast<int>(std::ceil((c[k] - half - origin_[k]) * inv - 1e-6));
      b[k] = static_cast<int>(std::ceil((c[k] + half - origin_[k]) * inv - 1e-6)) - 1;
      if (a[k] > b[k]) a[k] = b[k] = static_cast<int>(std::floor((c[k] - origin_[k]) * inv + 0.5));
      a[k] = std::max(a[k], box.lo[k]);
      b[k] = std::min(b[k], last[k]);
    }
    for (int x = a.x(); x <= b.x(); ++x)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int z = a.z(); z <= b.z(); ++z) {
          std::uint8_t& v =
              tileFor(x, y, z)[((x & (edge_ - 1)) * edge_ + (y & (edge_ - 1))) * edge_ + (z & (edge_ - 1))];
          occupied_ += v == 0;
          v = 1;
        }
  }
}

std::uint8_t* TiledOccupancy::tileFor(int x, int y, int z) {
  auto& t = data_[tileIndex(x >> shift_, y >> shift_, z >> shift_)];
  if (!t) {
    const std::size_t n = static_cast<std::size_t>(edge_) * edge_ * edge_;
    t = std::make_unique<std::uint8_t[]>(n);
    std::memset(t.get(), 0, n);
  }
  return t.get();
}

bool TiledOccupancy::mayBeOccupied(const VoxelBox& box) const {
  const Eigen::Vector3i a = box.lo, b = box.lo + box.dims - Eigen::Vector3i::Ones();
  for (int tx = a.x() >> shift_; tx <= b.x() >> shift_; ++tx)
    for (int ty = a.y() >> shift_; ty <= b.y() >> shift_; ++ty)
      for (int tz = a.z() >> shift_; tz <= b.z() >> shift_; ++tz)
        if (data_[tileIndex(tx, ty, tz)]) return true;
  return false;
}

void TiledOccupancy::extract(const VoxelBox& box, std::uint8_t* out) const {
  std::memset(out, 0, box.count());
  const int m = edge_ - 1;
  const Eigen::Vector3i a = box.lo, b = box.lo + box.dims;  // b exclusive
  for (int tx = a.x() >> shift_; tx <= (b.x() - 1) >> shift_; ++tx)
    for (int ty = a.y() >> shift_; ty <= (b.y() - 1) >> shift_; ++ty)
      for (int tz = a.z() >> shift_; tz <= (b.z() - 1) >> shift_; ++tz) {
        const std::uint8_t* t = data_[tileIndex(tx, ty, tz)].get();
        if (!t) continue;
        const int x0 = std::max(a.x(), tx << shift_), x1 = std::min(b.x(), (tx + 1) << shift_);
        const int y0 = std::max(a.y(), ty << shift_), y1 = std::min(b.y(), (ty + 1) << shift_);
        const int z0 = std::max(a.z(), tz << shift_), z1 = std::min(b.z(), (tz + 1) << shift_);
        for (int x = x0; x < x1; ++x)
          for (int y = y0; y < y1; ++y)
            std::memcpy(
                out + (static_cast<std::size_t>(x - a.x()) * box.dims.y() + (y - a.y())) * box.dims.z() +
                    (z0 - a.z()),
                t + ((x & m) * edge_ + (y & m)) * edge_ + (z0 & m), static_cast<std::size_t>(z1 - z0));
      }
}

std::uint64_t TiledOccupancy::digest() const {
  std::uint64_t h = hash64(dims_.data(), sizeof(int) * 3);
  h = hash64(&shift_, sizeof(shift_), h);
  const std::size_t n = static_cast<std::size_t>(edge_) * edge_ * edge_;
  for (std::size_t t = 0; t < data_.size(); ++t) {
    if (!data_[t]) continue;
    const std::uint64_t index = t;
    h = hash64(&index, sizeof(index), h);
    h = hash64(data_[t].get(), n, h);
  }
  return h;
}

std::size_t TiledOccupancy::allocatedBytes() const {
  std::size_t bytes = data_.size() * sizeof(data_[0]);
  for (const auto& t : data_)
    if (t) bytes += static_cast<std::size_t>(edge_) * edge_ * edge_;
  return bytes;
}

}  // namespace morphplan
