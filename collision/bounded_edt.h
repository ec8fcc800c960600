#pragma once
// Exact squared Euclidean distance transform of a voxel window, bounded: only distances up to
// a cap are computed (the field saturates beyond it), and only for an output box inside the
// window. Three 1-D passes (z by scanning, then y and x as lower envelopes of parabolas, after
// Felzenszwalb & Huttenlocher). Distances are between voxel centres, in cells; every distance
// up to the cap is exact (integers), everything beyond is kFarSquared. The same code serves the
// whole grid (window = output = grid) and one tile (window = tile + halo), so both give the
// same bits.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace morphplan {

/** Squared distance standing for "beyond the cap" (or no target at all). */
inline constexpr float kFarSquared = 1e20f;

/** A box of voxels [lo, lo + dims) in some grid. */
struct VoxelBox {
  /** First voxel. */
  Eigen::Vector3i lo = Eigen::Vector3i::Zero();
  /** Voxels per axis. */
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  /** Number of voxels. */
  std::size_t count() const {
    return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
           static_cast<std::size_t>(dims.z());
  }
};

/** Reusable buffers of the bounded transform (one per thread). */
class BoundedEdt {
 public:
  /** Receives one x line of the output: window y and z of the line and the squared distances
   *  indexed by window x (valid over the output box's x range). */
  using LineSink = std::function<void(int y, int z, const double* squared)>;
  /** Squared distance, in cells, from every voxel of `out` (a box in window coordinates) to
   *  the nearest window voxel whose occupancy byte equals `target`; kFarSquared where that is
   *  above capCells^2. `occ` has `window` voxels, z fastest; the result goes to `sink` one x
   *  line at a time. */
  void run(const std::uint8_t* occ, const Eigen::Vector3i& window, std::uint8_t target, const VoxelBox& out,
           int capCells, const LineSink& sink);

 private:
  // Lower envelope of the parabolas (q - p)^2 + f[p] over f_[0, n) into d_ (cap applied).
  void envelope(int n, double capSq);
  std::vector<float> a_;  // after the z and y passes: window x * window y * out z
  std::vector<int> v_;
  std::vector<double> z_, f_, d_;
};

}  // namespace morphplan
