#pragma once
// Obstacle-aware distance-to-go for the kinodynamic A* heuristic: a Dijkstra from the goal over a
// coarse 26-connected grid spanning the scene bounds, through the cells where the smallest allowed
// body fits, with step costs that grow where only a shrunken body fits (see docs/FRONTENDS.md,
// "Guide heuristic"). Its descent path also locates the narrow passages (narrow_passage.h).
#include <Eigen/Core>
#include <vector>

#include "collision/distance_field.h"
#include "core/scene.h"

namespace morphplan {

/** Radius-aware step costs of the guide grid. A cell whose clearance estimate c (signed distance
 *  at the body centre) lets only radius r_fit = clamp(c - margin, rLo, rHi) < rMax pass costs
 *  (1 + penaltyWeight ((r_fit - rMax) / rMax)^2) per metre instead of 1: the A*'s radius term
 *  a ((r - r_max)/r_max)^2 relative to its time term w_T at full speed, i.e. penaltyWeight = a / w_T. */
struct GuideCostModel {
  /** Weight of the radius penalty per metre (0: plain Euclidean steps). */
  double penaltyWeight = 0.0;
  /** Radius range of the mode, the regularisation's r_max and the safety margin, m. */
  double rLo = 0.0, rHi = 0.0, rMax = 0.0, margin = 0.0;
};

/** Geodesic distance-to-go on a coarse grid, in two levels: openness on cells of `resolution`,
 *  the Dijkstra on blocks of 2 x 2 x 2 cells whose connections follow the cells (two blocks are
 *  joined when an open cell of one touches an open cell of the other), so the search runs on
 *  8x fewer nodes without leaking through walls thinner than a block. */
class GuideDistanceField {
 public:
  /** Builds the field: a cell is open when its clearance estimate is >= minClearance - tolerance;
   *  the estimate is the signed distance at the cell centre, or, when that is within reach of
   *  the threshold, the largest stored field value among the field voxels within a quarter cell
   *  of its centre (so a slot narrower than a cell is found). Blocks far from obstacles are
   *  decided from their centre alone. The Dijkstra starts at the goal's block; steps cost their
   *  Euclidean length times the entered block's factor from `costs` (>= 1, from the block's best
   *  open cell). @param resolution cell size, m (> 0); blocks are twice that. */
  void build(const DistanceField& field, const Bounds& bounds, const Eigen::Vector3d& goal, double resolution,
             double minClearance, double tolerance, const GuideCostModel& costs = {});
  /** Lower-bound-style distance from p to the goal through open cells: the cell's grid distance
   *  minus one cell diagonal (p and the goal lie anywhere in their cells), at least 0. Negative
   *  (-1) when p's cell is outside the grid or was not reached. With a radius penalty it is a
   *  cost in metres-equivalent (>= the plain geodesic length). */
  double distance(const Eigen::Vector3d& p) const;
  /** Raw grid distance of block (ix, iy, iz); +inf when not reached or outside. */
  double cellDistance(int ix, int iy, int iz) const;
  /** Clearance estimate of the best open cell of the block holding p; -inf outside or closed. */
  double cellClearance(const Eigen::Vector3d& p) const;
  /** Steepest-descent path from p's block to the goal's block (p's block first), one point per
   *  block: the mean of its open cells' centres. Empty when p's block was not reached. */
  std::vector<Eigen::Vector3d> descentPath(const Eigen::Vector3d& p) const;
  /** Blocks per axis. */
  const Eigen::Vector3i& dimensions() const { return dims_; }
  /** Number of open cells (not blocks). */
  std::size_t openCells() const { return open_; }
  /** Wall time of the last build, s. */
  double buildTimeS() const { return buildTimeS_; }
  /** True after a successful build. */
  bool valid() const { return !dist_.empty(); }
  /** Block size (twice the cell size), m. */
  double resolution() const { return res_; }

 private:
  // Marks each block's open cells (mask_), its clearance estimate (clear_) and step factor;
  // counts the open cells.
  void openBlocks(const DistanceField& field, const Eigen::Vector3i& cells, double cellRes, double threshold,
                  const GuideCostModel& costs, std::vector<float>& factor);
  // The Dijkstra (Dial's buckets) from block gi over touching open cells into dist_.
  void propagate(int gi, std::vector<float>& factor);
  int index(int ix, int iy, int iz) const { return (ix * dims_.y() + iy) * dims_.z() + iz; }
  bool cellOf(const Eigen::Vector3d& p, Eigen::Vector3i& c) const;
  Eigen::Vector3d centre(int i) const;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // min corner of block (0, 0, 0)
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();    // blocks
  double res_ = 0.4, diag_ = 0.0;                     // block size and diagonal
  std::vector<float> dist_, clear_;
  std::vector<unsigned char> mask_;  // open cells of each block, bit (x << 2 | y << 1 | z)
  std::size_t open_ = 0;
  double buildTimeS_ = 0.0;
};

}  // namespace morphplan
