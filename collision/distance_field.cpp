// Builds the signed field: rasterise the octree's occupied leaves into a dense grid, then two
// DynamicEDT3D transforms (outside, and inside via the inverted occupancy).
#include "collision/distance_field.h"

#include <dynamicEDT3D/dynamicEDT3D.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/errors.h"

namespace morphplan {
namespace {

// Largest grid we agree to build (the transform needs ~24 bytes per voxel while it runs).
constexpr std::int64_t kMaxVoxels = 60'000'000;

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
// with DynamicEDT3D, saturated near maxCells; calls `store(index, cells)` for every voxel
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
        if ((occ[index] != 0) == invert) store(index, static_cast<double>(edt.getDistance(x, y, z)));
}

// One pass of the exact separable squared transform (lower envelope of parabolas, after
// Felzenszwalb & Huttenlocher) over n samples: f in, d out (both squared cells).
class EnvelopePass {
 public:
  explicit EnvelopePass(int n) : v_(n), z_(n + 1), f_(n), d_(n) {}
  double* input() { return f_.data(); }
  const double* output() const { return d_.data(); }
  void run(int n) {
    int k = -1;
    for (int q = 0; q < n; ++q) {
      if (f_[q] >= kFar) continue;  // no parabola there
      const double fq = f_[q] + static_cast<double>(q) * q;
      while (true) {
        if (k < 0) {
          k = 0;
          v_[0] = q;
          z_[0] = -kFar;
          z_[1] = kFar;
          break;
        }
        const int p = v_[k];
        const double s = (fq - (f_[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
        if (s <= z_[k]) {
          --k;
          continue;
        }
        ++k;
        v_[k] = q;
        z_[k] = s;
        z_[k + 1] = kFar;
        break;
      }
    }
    if (k < 0) {
      std::fill(d_.begin(), d_.begin() + n, kFar);
      return;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
      while (z_[k + 1] < q) ++k;
      const double dq = q - v_[k];
      d_[q] = dq * dq + f_[v_[k]];
    }
  }
  static constexpr double kFar = 1e20;

 private:
  std::vector<int> v_;
  std::vector<double> z_, f_, d_;
};

// Exact Euclidean distance in cells to the nearest voxel whose `occ != invert` (three 1-D
// passes, z then y then x); calls `store(index, cells)` for every voxel with occ == invert.
template <class Store>
void separableEdt(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occ, bool invert,
                  Store&& store) {
  const int nx = dims.x(), ny = dims.y(), nz = dims.z();
  std::vector<float> sq(occ.size());
  for (std::size_t i = 0; i < occ.size(); ++i)
    sq[i] = ((occ[i] != 0) != invert) ? 0.0f : static_cast<float>(EnvelopePass::kFar);
  EnvelopePass pass(std::max(nx, std::max(ny, nz)));
  auto line = [&](std::size_t start, std::ptrdiff_t stride, int n) {
    double* f = pass.input();
    for (int i = 0; i < n; ++i) f[i] = sq[start + i * stride];
    pass.run(n);
    const double* d = pass.output();
    for (int i = 0; i < n; ++i)
      sq[start + i * stride] = static_cast<float>(std::min(d[i], EnvelopePass::kFar));
  };
  const std::ptrdiff_t sy = nz, sx = static_cast<std::ptrdiff_t>(ny) * nz;
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y) line(x * sx + y * sy, 1, nz);
  for (int x = 0; x < nx; ++x)
    for (int z = 0; z < nz; ++z) line(x * sx + z, sy, ny);
  for (int y = 0; y < ny; ++y)
    for (int z = 0; z < nz; ++z) line(y * sy + z, sx, nx);
  for (std::size_t i = 0; i < occ.size(); ++i)
    if ((occ[i] != 0) == invert) store(i, std::sqrt(static_cast<double>(sq[i])));
}

}  // namespace

DistanceField::DistanceField(const octomap::OcTree& octree, const Bounds& bounds, double resolution,
                             double maxDistance, EdtMethod method)
    : resolution_(resolution), invResolution_(1.0 / resolution), maxDistance_(maxDistance) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("distance field", "resolution must be positive, got " + std::to_string(resolution));
  if (!(maxDistance > 0.0) || !std::isfinite(maxDistance))
    throw InputError("distance field", "max distance must be positive");
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || !(bounds.max.array() > bounds.min.array()).all())
    throw InputError("distance field", "bounds must be finite with max > min");

  // Voxel centres at (k + 1/2) res, one voxel of padding beyond the bounds on every side.
  Eigen::Vector3i first, last;
  for (int a = 0; a < 3; ++a) {
    first[a] = static_cast<int>(std::floor(bounds.min[a] * invResolution_)) - 1;
    last[a] = static_cast<int>(std::floor(bounds.max[a] * invResolution_)) + 1;
  }
  dims_ = last - first + Eigen::Vector3i::Ones();
  origin_ = (first.cast<double>().array() + 0.5).matrix() * resolution_;
  const std::int64_t voxels = static_cast<std::int64_t>(dims_.x()) * dims_.y() * dims_.z();
  if (voxels > kMaxVoxels)
    throw InputError("distance field",
                     "grid of " + std::to_string(voxels) + " voxels is too large; use a coarser resolution");

  // Occupancy from the occupied leaves (coarse leaves fill every voxel centre they cover).
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(voxels), 0);
  const Eigen::Vector3d lo = origin_ - Eigen::Vector3d::Constant(0.5 * resolution_);
  const Eigen::Vector3d hi = lo + dims_.cast<double>() * resolution_;
  const octomap::point3d bbxMin(lo.x(), lo.y(), lo.z()), bbxMax(hi.x(), hi.y(), hi.z());
  for (auto it = octree.begin_leafs_bbx(bbxMin, bbxMax), end = octree.end_leafs_bbx(); it != end; ++it) {
    if (!octree.isNodeOccupied(*it)) continue;
    const double half = 0.5 * it.getSize();
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    Eigen::Vector3i a, b;
    for (int k = 0; k < 3; ++k) {
      // Voxel centres inside [c - half, c + half) in grid units.
      a[k] = static_cast<int>(std::ceil((c[k] - half - origin_[k]) * invResolution_ - 1e-6));
      b[k] = static_cast<int>(std::ceil((c[k] + half - origin_[k]) * invResolution_ - 1e-6)) - 1;
      if (a[k] > b[k]) a[k] = b[k] = static_cast<int>(std::floor((c[k] - origin_[k]) * invResolution_ + 0.5));
      a[k] = std::max(a[k], 0);
      b[k] = std::min(b[k], dims_[k] - 1);
    }
    for (int x = a.x(); x <= b.x(); ++x)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int z = a.z(); z <= b.z(); ++z)
          occ[(static_cast<std::size_t>(x) * dims_.y() + y) * dims_.z() + z] = 1;
  }
  occupiedCount_ = static_cast<std::size_t>(std::count(occ.begin(), occ.end(), std::uint8_t{1}));

  data_.assign(occ.size(), static_cast<float>(maxDistance_));
  const double maxCells = maxDistance_ * invResolution_ + 0.5;
  const double maxD = maxDistance_;
  const double res = resolution_;
  const auto storeOutside = [&](std::size_t i, double cells) {
    data_[i] = static_cast<float>(std::min(maxD, (cells - 0.5) * res));
  };
  const auto storeInside = [&](std::size_t i, double cells) {
    data_[i] = static_cast<float>(-std::min(maxD, (cells - 0.5) * res));
  };
  if (occupiedCount_ == 0) return;  // all free: maxDistance everywhere
  if (method == EdtMethod::DynamicEdt3d) {
    dynamicEdt(dims_, occ, false, maxCells, storeOutside);
    dynamicEdt(dims_, occ, true, maxCells, storeInside);
  } else {
    separableEdt(dims_, occ, false, storeOutside);
    separableEdt(dims_, occ, true, storeInside);
  }
}

std::shared_ptr<const DistanceField> DistanceField::fromScene(const Scene& scene, double maxDistance,
                                                              EdtMethod method) {
  if (!scene.octree)
    throw InputError(scene.sourcePath.empty() ? "scene" : scene.sourcePath, "scene has no octree");
  return std::make_shared<const DistanceField>(*scene.octree, scene.bounds, scene.resolution, maxDistance,
                                               method);
}

}  // namespace morphplan
