#pragma once
// Per-block state of the guide grid (guide_distance_field.h): a block is 2 x 2 x 2 cells; its
// openness (which cells the smallest body fits, its clearance estimate, its step-cost factor) is
// computed from the distance field the first time the block is touched, and the blocks live in
// tiles of 4 x 4 x 4 allocated on first touch. So time and memory follow the region the guide
// search visits (a corridor between start and goal), not the scene bounds.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "collision/distance_field.h"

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

/** One block of the guide grid: openness and the guide search's label. */
struct GuideBlock {
  /** Search label: distance from the goal's block (+inf until reached). */
  float dist = std::numeric_limits<float>::infinity();
  /** Clearance estimate of the best open cell (-inf when no cell is open). */
  float clear = -std::numeric_limits<float>::infinity();
  /** Step-cost factor of entering the block (>= 1). */
  float factor = 1.0f;
  /** Open cells, bit (x << 2 | y << 1 | z). */
  unsigned char mask = 0;
  /** Openness computed (kOpened), label final (kSettled). */
  unsigned char flags = 0;
  /** Flag bits. */
  static constexpr unsigned char kOpened = 1, kSettled = 2;
  /** True once the search has made `dist` final. */
  bool settled() const { return (flags & kSettled) != 0; }
};

/** Blocks of 2 x 2 x 2 cells over a box, computed on first touch (see the file comment). */
class GuideBlocks {
 public:
  /** Sets the grid up: `cells` cells of `cellRes` per axis from `origin` (blocks: half as many,
   *  rounded up); a cell is open when its clearance estimate is >= threshold; step factors from
   *  `costs`. The field must outlive the blocks. Every block is forgotten, except with `keep`
   *  and the same field and arguments as the last reset: then the openness already computed is
   *  kept (a guide rebuilt for its repair does not open every block again) and only the search
   *  labels and the edits are undone; `keep` promises the field has not changed since. */
  void reset(const DistanceField& field, const Eigen::Vector3d& origin, const Eigen::Vector3i& cells,
             double cellRes, double threshold, const GuideCostModel& costs, bool keep = false);
  /** Block (ix, iy, iz) as at(), for a change of its openness (mask, factor) that the next
   *  reset undoes. */
  GuideBlock& edit(int ix, int iy, int iz) {
    GuideBlock& b = at(ix, iy, iz);
    edits_.push_back({&b, b});
    return b;
  }
  /** Block (ix, iy, iz), its openness computed if it was not yet; the caller keeps it inside
   *  dimensions(). The reference stays valid until the next reset(). */
  GuideBlock& at(int ix, int iy, int iz) {
    std::unique_ptr<Tile>& t = tiles_[tileIndex(ix >> kTileBits, iy >> kTileBits, iz >> kTileBits)];
    if (!t) allocate(t);
    GuideBlock& b =
        t->blocks[(ix & kTileMask) << (2 * kTileBits) | (iy & kTileMask) << kTileBits | (iz & kTileMask)];
    if (!(b.flags & GuideBlock::kOpened)) open(ix, iy, iz, b);
    return b;
  }
  /** Blocks per axis. */
  const Eigen::Vector3i& dimensions() const { return dims_; }
  /** Blocks whose openness was computed. */
  std::size_t openedBlocks() const { return opened_; }
  /** Open cells among them. */
  std::size_t openCells() const { return openCells_; }
  /** Bytes held by the block tiles and their table. */
  std::size_t memoryBytes() const {
    return tilesAllocated_ * sizeof(Tile) + tiles_.capacity() * sizeof(std::unique_ptr<Tile>);
  }

 private:
  static constexpr int kTileBits = 2, kTileMask = (1 << kTileBits) - 1, kTileSize = 1 << (3 * kTileBits);
  struct Tile {
    GuideBlock blocks[kTileSize];
  };
  std::size_t tileIndex(int tx, int ty, int tz) const {
    return (static_cast<std::size_t>(tx) * tileDims_.y() + ty) * tileDims_.z() + tz;
  }
  void allocate(std::unique_ptr<Tile>& t);
  // Computes the openness of block (ix, iy, iz) into b.
  void open(int ix, int iy, int iz, GuideBlock& b);
  double stepFactor(double estimate) const;

  const DistanceField* field_ = nullptr;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i cells_ = Eigen::Vector3i::Zero(), dims_ = Eigen::Vector3i::Zero(),
                  tileDims_ = Eigen::Vector3i::Zero();
  double cellRes_ = 0.2, threshold_ = 0.0, cellReach_ = 0.0;
  GuideCostModel costs_;
  std::vector<std::unique_ptr<Tile>> tiles_;
  std::vector<std::pair<GuideBlock*, GuideBlock>> edits_;  // edited blocks as opened, oldest first
  std::size_t tilesAllocated_ = 0, opened_ = 0, openCells_ = 0;
};

}  // namespace morphplan
