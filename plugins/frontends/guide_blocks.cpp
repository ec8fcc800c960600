#include "plugins/frontends/guide_blocks.h"

#include <algorithm>
#include <cmath>

namespace morphplan {

namespace {

// The clearance estimate of a cell centred at c from the field value there: when that is below
// the threshold but within reach of it, the largest stored value among the field voxels within
// a quarter cell of the centre (at least the nearest one), so a cell is not opened by free space
// at its border, which would let the grid leak through walls thinner than a cell between two
// such cells.
double cellEstimate(const DistanceField& field, const Eigen::Vector3d& c, double cellRes, double threshold,
                    double cellReach) {
  double est = field.distance(c);
  if (!(est < threshold && est + cellReach >= threshold)) return est;
  const double fres = field.resolution();
  const Eigen::Vector3d forigin = field.origin();
  const Eigen::Vector3i fdims = field.dimensions();
  auto voxelRange = [&](int axis, double mid, int& lo, int& hi) {
    const double f = (mid - forigin[axis]) / fres, q = 0.25 * cellRes / fres + 1e-9;
    lo = static_cast<int>(std::ceil(f - q));
    hi = static_cast<int>(std::floor(f + q));
    if (lo > hi) lo = hi = static_cast<int>(std::lround(f));
    lo = std::max(0, lo);
    hi = std::min(fdims[axis] - 1, hi);
  };
  int x0, x1, y0, y1, z0, z1;
  voxelRange(0, c.x(), x0, x1);
  voxelRange(1, c.y(), y0, y1);
  voxelRange(2, c.z(), z0, z1);
  double top = -std::numeric_limits<double>::infinity();
  for (int vx = x0; vx <= x1; ++vx)
    for (int vy = y0; vy <= y1; ++vy)
      for (int vz = z0; vz <= z1; ++vz) top = std::max(top, field.voxelDistance(vx, vy, vz));
  return std::max(est, top);
}

}  // namespace

void GuideBlocks::reset(const DistanceField& field, const Eigen::Vector3d& origin,
                        const Eigen::Vector3i& cells, double cellRes, double threshold,
                        const GuideCostModel& costs, bool keep) {
  const bool same = keep && field_ == &field && origin_ == origin && cells_ == cells && cellRes_ == cellRes &&
                    threshold_ == threshold && costs_.penaltyWeight == costs.penaltyWeight &&
                    costs_.rLo == costs.rLo && costs_.rHi == costs.rHi && costs_.rMax == costs.rMax &&
                    costs_.margin == costs.margin && !tiles_.empty();
  if (same) {
    // Undo the edits newest first (a block edited twice gets its first saved state back), then
    // clear every label: the blocks are as if opened afresh.
    for (auto it = edits_.rbegin(); it != edits_.rend(); ++it) *it->first = it->second;
    edits_.clear();
    for (const auto& t : tiles_) {
      if (!t) continue;
      for (GuideBlock& b : t->blocks) {
        b.dist = std::numeric_limits<float>::infinity();
        b.flags &= GuideBlock::kOpened;
      }
    }
    return;
  }
  edits_.clear();
  field_ = &field;
  origin_ = origin;
  cells_ = cells;
  cellRes_ = cellRes;
  threshold_ = threshold;
  costs_ = costs;
  // Reach of a cell's estimate above the field at its centre: voxels within a quarter cell of
  // the centre, or the nearest voxel.
  cellReach_ = 0.25 * std::sqrt(3.0) * cellRes + 0.5 * std::sqrt(3.0) * field.resolution();
  for (int k = 0; k < 3; ++k) {
    dims_[k] = (cells[k] + 1) / 2;
    tileDims_[k] = (dims_[k] + kTileMask) >> kTileBits;
  }
  tiles_.clear();
  tiles_.shrink_to_fit();
  tiles_.resize(static_cast<std::size_t>(tileDims_.x()) * tileDims_.y() * tileDims_.z());
  tilesAllocated_ = opened_ = openCells_ = 0;
}

void GuideBlocks::allocate(std::unique_ptr<Tile>& t) {
  t = std::make_unique<Tile>();
  ++tilesAllocated_;
}

double GuideBlocks::stepFactor(double est) const {
  if (!(costs_.penaltyWeight > 0.0 && costs_.rHi > costs_.rLo)) return 1.0;
  const double r = std::clamp(est - costs_.margin, costs_.rLo, costs_.rHi);
  if (r >= costs_.rMax) return 1.0;
  const double e = (r - costs_.rMax) / costs_.rMax;
  return 1.0 + costs_.penaltyWeight * e * e;
}

void GuideBlocks::open(int bx, int by, int bz, GuideBlock& b) {
  b.flags |= GuideBlock::kOpened;
  ++opened_;
  const double sqrt3 = std::sqrt(3.0), res = 2.0 * cellRes_;
  const double blockHalfDiag = 0.5 * sqrt3 * res, cellCentreOffset = 0.5 * sqrt3 * cellRes_;
  // Bits of the cells that exist (an odd cell count leaves the last blocks half full).
  unsigned char exist = 0;
  for (int l = 0; l < 8; ++l) {
    const int cx = 2 * bx + (l >> 2), cy = 2 * by + ((l >> 1) & 1), cz = 2 * bz + (l & 1);
    if (cx < cells_.x() && cy < cells_.y() && cz < cells_.z()) exist |= static_cast<unsigned char>(1 << l);
  }
  const Eigen::Vector3d bc = origin_ + res * Eigen::Vector3d(bx + 0.5, by + 0.5, bz + 0.5);
  const double dB = field_->distance(bc);
  // The field is 1-Lipschitz: a block clear by more than its half-diagonal is open everywhere;
  // one far below cannot hold an open cell.
  if (dB - blockHalfDiag >= threshold_) {
    b.mask = exist;
    b.clear = static_cast<float>(dB);
    b.factor = static_cast<float>(stepFactor(dB - blockHalfDiag));
    openCells_ += static_cast<std::size_t>(__builtin_popcount(exist));
    return;
  }
  if (dB + cellCentreOffset + cellReach_ < threshold_) return;
  double best = -std::numeric_limits<double>::infinity();
  unsigned char m = 0;
  for (int l = 0; l < 8; ++l) {
    if (!(exist >> l & 1)) continue;
    const Eigen::Vector3d c =
        origin_ + cellRes_ * Eigen::Vector3d(2 * bx + (l >> 2) + 0.5, 2 * by + ((l >> 1) & 1) + 0.5,
                                             2 * bz + (l & 1) + 0.5);
    const double est = cellEstimate(*field_, c, cellRes_, threshold_, cellReach_);
    if (est >= threshold_) {
      m |= static_cast<unsigned char>(1 << l);
      best = std::max(best, est);
      ++openCells_;
    }
  }
  b.mask = m;
  if (m) {
    b.clear = static_cast<float>(best);
    b.factor = static_cast<float>(stepFactor(best));
  }
}

}  // namespace morphplan
