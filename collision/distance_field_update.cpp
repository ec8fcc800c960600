// The incremental update of a DistanceField: a voxel's stored value depends only on the
// occupancy within the saturation distance (capCells) of it, so after a change inside a box
// only the voxels within capCells of the box can change, and their exact values come from
// the bounded transform over a window reaching capCells further. Distances within the cap are
// exact integers in any window that holds every target within the cap, so the bits equal
// those of the whole-grid transform.
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "collision/distance_field.h"
#include "collision/distance_field_lazy.h"

namespace morphplan {

namespace {

// `box` clipped to [0, dims); dims zero when nothing is left.
VoxelBox clipped(const VoxelBox& box, const Eigen::Vector3i& dims) {
  VoxelBox out;
  out.lo = box.lo.cwiseMax(0);
  const Eigen::Vector3i hi = (box.lo + box.dims).cwiseMin(dims);
  out.dims = (hi - out.lo).cwiseMax(0);
  return out;
}

VoxelBox dilated(const VoxelBox& box, int cells, const Eigen::Vector3i& dims) {
  VoxelBox out;
  out.lo = box.lo - Eigen::Vector3i::Constant(cells);
  out.dims = box.dims + Eigen::Vector3i::Constant(2 * cells);
  return clipped(out, dims);
}

}  // namespace

// Writes one voxel's value to its own tile and to the aprons of the tiles below it, in every
// tile that has values (tiles not computed yet stay lazy).
void DistanceField::storeUpdated(int x, int y, int zz, float value) {
  Lazy& z = *lazy_;
  const int edge = 1 << shift_;
  int tx[2], lx[2], ty[2], ly[2], tz[2], lz[2];
  const auto owners = [&](int v, int* tv, int* lv) {
    tv[0] = v >> shift_;
    lv[0] = v & mask_;
    if (lv[0] == 0 && v > 0) {
      tv[1] = tv[0] - 1;
      lv[1] = edge;
      return 2;
    }
    return 1;
  };
  const int nx = owners(x, tx, lx), ny = owners(y, ty, ly), nz = owners(zz, tz, lz);
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < nz; ++c) {
        float* tile =
            z.owned[(static_cast<std::size_t>(tx[a]) * tiles_.y() + ty[b]) * tiles_.z() + tz[c]].get();
        if (tile) tile[lx[a] * strideX_ + ly[b] * strideY_ + lz[c]] = value;
      }
}

std::size_t DistanceField::update(const octomap::OcTree& octree, const VoxelBox& changed) {
  Lazy& z = *lazy_;
  std::lock_guard<std::mutex> lock(z.mutex);
  if (!z.updatable)
    throw std::logic_error("DistanceField::update on a field built without options.updatable");
  const auto t0 = std::chrono::steady_clock::now();
  const VoxelBox box = clipped(changed, dims_);
  if (box.count() == 0) return 0;
  z.occupancy->rasterise(octree, box);
  occupiedCount_ = z.occupancy->occupiedCount();
  const VoxelBox out = dilated(box, z.capCells, dims_);
  const VoxelBox window = dilated(out, z.capCells, dims_);

  // Every computed tile whose values or apron meet `out` gets values of its own to write into
  // (it may share the constant far tile); tiles not computed yet are left lazy.
  const Eigen::Vector3i t0i = (out.lo - Eigen::Vector3i::Ones()).cwiseMax(0) / (1 << shift_);
  const Eigen::Vector3i t1i = (out.lo + out.dims - Eigen::Vector3i::Ones()) / (1 << shift_);
  std::vector<std::size_t> touched;
  for (int tx = t0i.x(); tx <= t1i.x(); ++tx)
    for (int ty = t0i.y(); ty <= t1i.y(); ++ty)
      for (int tz = t0i.z(); tz <= t1i.z(); ++tz) {
        const std::size_t t = (static_cast<std::size_t>(tx) * tiles_.y() + ty) * tiles_.z() + tz;
        const float* current = table_[t].load(std::memory_order_relaxed);
        if (!current) continue;
        if (!z.owned[t]) {
          z.owned[t].reset(new float[z.tileFloats]);
          std::memcpy(z.owned[t].get(), current, z.tileFloats * sizeof(float));
          table_[t].store(z.owned[t].get(), std::memory_order_release);
        }
        touched.push_back(t);
      }

  z.window.resize(window.count());
  z.occupancy->extract(window, z.window.data());
  VoxelBox local = out;
  local.lo = out.lo - window.lo;
  const double res = resolution_, maxD = maxDistance_;
  const std::size_t wsx = static_cast<std::size_t>(window.dims.y()) * window.dims.z();
  for (const std::uint8_t target : {std::uint8_t{1}, std::uint8_t{0}}) {
    const bool inside = target == 0;
    z.edt.run(z.window.data(), window.dims, target, local, z.capCells, [&](int y, int zz, const double* sq) {
      const std::uint8_t* o = z.window.data() + static_cast<std::size_t>(y) * window.dims.z() + zz;
      for (int x = local.lo.x(); x < local.lo.x() + local.dims.x(); ++x)
        if ((o[x * wsx] != 0) == inside)
          storeUpdated(window.lo.x() + x, window.lo.y() + y, window.lo.z() + zz,
                       storedValue(sq[x], res, maxD, inside));
    });
  }

  // Tiles that became far everywhere share the constant tile again.
  const float far = static_cast<float>(maxDistance_);
  for (const std::size_t t : touched) {
    const float* v = z.owned[t].get();
    if (!std::all_of(v, v + z.tileFloats, [far](float x) { return x == far; })) continue;
    table_[t].store(z.far.get(), std::memory_order_release);
    z.owned[t].reset();
  }
  z.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out.count();
}

}  // namespace morphplan
