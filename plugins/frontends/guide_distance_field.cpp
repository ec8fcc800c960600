#include "plugins/frontends/guide_distance_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace morphplan {

namespace {

// For each of the 26 block offsets (dx, dy, dz in -1..1, z fastest, (0,0,0) skipped) and each
// mask of cells of a block: the cells of the neighbouring block that touch one of them.
struct TouchTable {
  unsigned char touch[26][256];
};

const TouchTable& touchTable() {
  static const TouchTable table = [] {
    TouchTable t{};
    int k = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const int d[3] = {dx, dy, dz};
          unsigned char reach[8];
          for (int la = 0; la < 8; ++la) {
            reach[la] = 0;
            const int a[3] = {la >> 2, (la >> 1) & 1, la & 1};
            for (int lb = 0; lb < 8; ++lb) {
              const int b[3] = {lb >> 2, (lb >> 1) & 1, lb & 1};
              bool adj = true;
              for (int ax = 0; ax < 3; ++ax) adj = adj && std::abs(2 * d[ax] + b[ax] - a[ax]) <= 1;
              if (adj) reach[la] = static_cast<unsigned char>(reach[la] | (1 << lb));
            }
          }
          for (int mask = 0; mask < 256; ++mask) {
            unsigned char u = 0;
            for (int la = 0; la < 8; ++la)
              if (mask >> la & 1) u = static_cast<unsigned char>(u | reach[la]);
            t.touch[k][mask] = u;
          }
          ++k;
        }
    return t;
  }();
  return table;
}

// The 26 block offsets in the touch table's order.
struct Offsets {
  Eigen::Vector3i d[26];
};

const Offsets& offsets() {
  static const Offsets o = [] {
    Offsets t;
    int m = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if (dx != 0 || dy != 0 || dz != 0) t.d[m++] = Eigen::Vector3i(dx, dy, dz);
    return t;
  }();
  return o;
}

// Blocks per axis: the queue stores coordinates in 16 bits.
constexpr int kMaxAxisBlocks = 65535;

// Scale of the heuristic below the grid distance. The margin it leaves per step (0.2 % of a
// block) exceeds the float rounding of a label below 16 000 m, so the heuristic stays consistent
// in the labels' own arithmetic and every settled label is exact.
constexpr double kHeuristicScale = 0.998;
// The aimed (lazy) search is used when its rough corridor is below this share of the grid;
// otherwise the whole grid is opened in memory order and labelled by Dial's buckets (cheaper per
// block when most blocks are settled anyway, e.g. a corridor-shaped scene end to end).
constexpr double kEagerShare = 0.5;
// Largest grid: the tile table stays a few MB.
constexpr double kMaxBlocks = 1073741824.0;

}  // namespace

void GuideDistanceField::build(const DistanceField& field, const Bounds& bounds, const Eigen::Vector3d& goal,
                               double resolution, double minClearance, double tolerance,
                               const GuideCostModel& costs, const std::optional<Eigen::Vector3d>& start) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(resolution > 0.0)) throw InputError("guide_resolution_m", "must be positive");
  const double cellRes = resolution;
  res_ = 2.0 * cellRes;
  diag_ = std::sqrt(3.0) * res_;
  origin_ = bounds.min;
  const Eigen::Vector3d size = bounds.size();
  Eigen::Vector3i cells;
  double blocks = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double c = std::max(1.0, std::ceil(size[k] / cellRes - 1e-9));
    if (!(c <= 2.0 * kMaxAxisBlocks))
      throw InputError("guide_resolution_m", "guide grid over 131070 cells along an axis");
    cells[k] = static_cast<int>(c);
    blocks *= (cells[k] + 1) / 2;
  }
  if (blocks > kMaxBlocks) throw InputError("guide_resolution_m", "guide grid over 8 G cells");
  blocks_.reset(field, origin_, cells, cellRes, minClearance - tolerance, costs, keepOpenness_);
  for (int k = 0; k < 26; ++k) step_[k] = static_cast<float>(res_ * offsets().d[k].cast<double>().norm());
  for (int k = 0; k < 3; ++k) hStep_[k] = kHeuristicScale * res_ * std::sqrt(k + 1.0);
  queue_ = {};
  settled_ = queueCapacity_ = 0;
  buildTimeS_ = 0.0;
  valid_ = true;
  aimed_ = start && cellOf(*start, target_);
  Eigen::Vector3i g;
  const bool hasGoal = cellOf(goal, g);
  for (const Eigen::Vector3d& q : closedPoints_) {
    Eigen::Vector3i c;
    if (cellOf(q, c) && !(hasGoal && c == g)) blocks_.edit(c.x(), c.y(), c.z()).mask = 0;
  }
  const bool eager =
      strategy_ == GuideStrategy::Eager ||
      (strategy_ == GuideStrategy::Auto && (!aimed_ || !hasGoal || corridorShare(g) >= kEagerShare));
  if (eager) aimed_ = false;
  if (hasGoal) {
    GuideBlock& b = blocks_.edit(g.x(), g.y(), g.z());
    if (b.mask == 0) {  // the goal is feasible even if its cells are not
      b.mask = 0xFF;
      b.factor = 1.0f;
    }
    b.dist = 0.0f;
    if (eager)
      settleAll(g);
    else
      push(g, 0.0f);
  } else if (eager) {
    for (int x = 0; x < blocks_.dimensions().x(); ++x)  // every block opened all the same
      for (int y = 0; y < blocks_.dimensions().y(); ++y)
        for (int z = 0; z < blocks_.dimensions().z(); ++z) blocks_.at(x, y, z);
  }
  if (aimed_) settle(target_);
  buildTimeS_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double GuideDistanceField::corridorShare(const Eigen::Vector3i& g) const {
  // The box of the two blocks grown by a quarter of their distance and 2 m (5 blocks at the
  // default size), a rough bound of what the aimed search settles, against the whole grid.
  const Eigen::Vector3i& d = blocks_.dimensions();
  const double grow = 0.25 * (g - target_).cast<double>().norm() + 2.0 / res_;
  double share = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::max(0.0, std::min(g[k], target_[k]) - grow);
    const double hi = std::min(static_cast<double>(d[k]), std::max(g[k], target_[k]) + 1 + grow);
    share *= (hi - lo) / d[k];
  }
  return share;
}

void GuideDistanceField::settleAll(const Eigen::Vector3i& g) const {
  // Every block opened in the field's memory order, reached through a dense table of block
  // pointers (z fastest) so the relaxation below needs no tile lookups.
  const Eigen::Vector3i& d = blocks_.dimensions();
  const int nx = d.x(), ny = d.y(), nz = d.z(), nyz = ny * nz;
  std::vector<GuideBlock*> table(static_cast<std::size_t>(nx) * nyz);
  std::vector<unsigned char> border(table.size(), 0);
  for (int x = 0, i = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y)
      for (int z = 0; z < nz; ++z, ++i) {
        table[static_cast<std::size_t>(i)] = &blocks_.at(x, y, z);
        border[static_cast<std::size_t>(i)] =
            x == 0 || y == 0 || z == 0 || x == nx - 1 || y == ny - 1 || z == nz - 1;
      }
  const Offsets& off = offsets();
  int delta[26];
  for (int k = 0; k < 26; ++k) delta[k] = (off.d[k].x() * ny + off.d[k].y()) * nz + off.d[k].z();
  // Dial's bucket queue with buckets one block wide: every step costs at least one block
  // (factor >= 1), so a block popped from bucket k can only improve blocks in later buckets,
  // and each bucket is final when it is reached (exact Dijkstra without a heap).
  const double invRes = 1.0 / res_;
  std::vector<std::vector<int>> buckets(1);
  buckets[0].push_back((g.x() * ny + g.y()) * nz + g.z());
  const unsigned char(*touch)[256] = touchTable().touch;
  for (std::size_t b = 0; b < buckets.size(); ++b) {
    // Indexed, not by reference: a push may grow `buckets` and move its elements.
    for (std::size_t q = 0; q < buckets[b].size(); ++q) {
      const int i = buckets[b][q];
      GuideBlock& u = *table[static_cast<std::size_t>(i)];
      if (static_cast<std::size_t>(u.dist * invRes) != b) continue;  // stale entry
      if (!u.settled()) ++settled_;
      u.flags |= GuideBlock::kSettled;
      // Interior blocks skip the per-neighbour bounds test (and the index divisions).
      const bool interior = !border[static_cast<std::size_t>(i)];
      const Eigen::Vector3i c =
          interior ? Eigen::Vector3i::Zero() : Eigen::Vector3i(i / nyz, (i / nz) % ny, i % nz);
      for (int k = 0; k < 26; ++k) {
        if (!interior && !inside(c + off.d[k])) continue;
        const int j = i + delta[k];
        GuideBlock& v = *table[static_cast<std::size_t>(j)];
        if (!(touch[k][u.mask] & v.mask)) continue;
        const float nd = u.dist + step_[k] * v.factor;
        if (nd < v.dist) {
          v.dist = nd;
          const std::size_t nb = static_cast<std::size_t>(nd * invRes);
          // Steps are at most sqrt(3) blocks times the largest factor: a few buckets ahead.
          if (nb >= buckets.size()) buckets.resize(nb + 1);
          buckets[nb].push_back(j);
        }
      }
    }
    std::vector<int>().swap(buckets[b]);
  }
}

double GuideDistanceField::towardsStart(const Eigen::Vector3i& c) const {
  if (!aimed_) return 0.0;
  const int x = std::abs(c.x() - target_.x()), y = std::abs(c.y() - target_.y()),
            z = std::abs(c.z() - target_.z());
  const int lo = std::min(x, std::min(y, z)), hi = std::max(x, std::max(y, z)), mid = x + y + z - lo - hi;
  // Diagonal, face-diagonal and straight steps of the 26-connected grid, pre-scaled in build().
  return hStep_[2] * lo + hStep_[1] * (mid - lo) + hStep_[0] * (hi - mid);
}

void GuideDistanceField::push(const Eigen::Vector3i& c, float label) const {
  queue_.push(Entry{label + towardsStart(c), static_cast<std::uint16_t>(c.x()),
                    static_cast<std::uint16_t>(c.y()), static_cast<std::uint16_t>(c.z())});
}

double GuideDistanceField::settle(const Eigen::Vector3i& c, double bound) const {
  if (!valid_ || !inside(c)) return std::numeric_limits<double>::infinity();
  const GuideBlock& b = blocks_.at(c.x(), c.y(), c.z());
  if (b.settled()) return b.dist;
  if (b.mask == 0) return std::numeric_limits<double>::infinity();  // never entered
  const auto t0 = std::chrono::steady_clock::now();
  // Consistency: b's final f = label + h is >= the f of every entry still queued, so once the
  // queue's least f minus h(b) reaches the bound, b's label cannot be below it.
  const double hb = towardsStart(c);
  while (!b.settled() && !queue_.empty() && queue_.top().f - hb < bound) settleNext();
  buildTimeS_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b.settled() ? b.dist : std::numeric_limits<double>::infinity();
}

void GuideDistanceField::settleNext() const {
  const Entry e = queue_.top();
  queue_.pop();
  const Eigen::Vector3i c(e.x, e.y, e.z);
  GuideBlock& u = blocks_.at(c.x(), c.y(), c.z());
  // Stale: a lower label was queued later with a lower f and settled the block first.
  if (u.settled()) return;
  u.flags |= GuideBlock::kSettled;
  ++settled_;
  const TouchTable& tt = touchTable();
  const Offsets& off = offsets();
  for (int k = 0; k < 26; ++k) {
    const Eigen::Vector3i n = c + off.d[k];
    if (!inside(n)) continue;
    GuideBlock& v = blocks_.at(n.x(), n.y(), n.z());
    if (v.settled() || !(tt.touch[k][u.mask] & v.mask)) continue;
    const float nd = u.dist + step_[k] * v.factor;
    if (nd < v.dist) {
      v.dist = nd;
      push(n, nd);
    }
  }
  queueCapacity_ = std::max(queueCapacity_, queue_.size());
}

bool GuideDistanceField::inside(const Eigen::Vector3i& c) const {
  const Eigen::Vector3i& d = blocks_.dimensions();
  return c.x() >= 0 && c.y() >= 0 && c.z() >= 0 && c.x() < d.x() && c.y() < d.y() && c.z() < d.z();
}

bool GuideDistanceField::cellOf(const Eigen::Vector3d& p, Eigen::Vector3i& c) const {
  const Eigen::Vector3i& dims = blocks_.dimensions();
  for (int k = 0; k < 3; ++k) {
    const double f = std::floor((p[k] - origin_[k]) / res_);
    if (!(f >= 0.0) || f >= dims[k]) {
      // Points on the max face belong to the last cell.
      if (f == dims[k] && p[k] - origin_[k] <= dims[k] * res_ + 1e-9) {
        c[k] = dims[k] - 1;
        continue;
      }
      return false;
    }
    c[k] = static_cast<int>(f);
  }
  return true;
}

double GuideDistanceField::cellDistance(int ix, int iy, int iz) const {
  return settle(Eigen::Vector3i(ix, iy, iz));
}

unsigned char GuideDistanceField::cellMask(int ix, int iy, int iz) const {
  const Eigen::Vector3i c(ix, iy, iz);
  return valid_ && inside(c) ? blocks_.at(ix, iy, iz).mask : 0;
}

double GuideDistanceField::stepFactor(int ix, int iy, int iz) const {
  const Eigen::Vector3i c(ix, iy, iz);
  return valid_ && inside(c) ? blocks_.at(ix, iy, iz).factor : 1.0;
}

double GuideDistanceField::cellClearance(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  if (!valid_ || !cellOf(p, c)) return -std::numeric_limits<double>::infinity();
  return blocks_.at(c.x(), c.y(), c.z()).clear;  // -inf when closed
}

double GuideDistanceField::distance(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  if (!valid_ || !cellOf(p, c)) return -1.0;
  const double d = settle(c);
  if (!std::isfinite(d)) return -1.0;
  return std::max(0.0, d - diag_);
}

std::vector<Eigen::Vector3d> GuideDistanceField::descentPath(const Eigen::Vector3d& p) const {
  std::vector<Eigen::Vector3d> path;
  Eigen::Vector3i c;
  if (!valid_ || !cellOf(p, c)) return path;
  double d = settle(c);
  if (!std::isfinite(d)) return path;
  const Eigen::Vector3i& dims = blocks_.dimensions();
  const std::size_t guard = static_cast<std::size_t>(dims.x()) * dims.y() * dims.z();
  while (path.size() < guard) {
    const unsigned char mk = blocks_.at(c.x(), c.y(), c.z()).mask;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int cnt = 0;
    for (int l = 0; l < 8; ++l)
      if (mk >> l & 1) {
        mean += Eigen::Vector3d((l >> 2) - 0.5, ((l >> 1) & 1) - 0.5, (l & 1) - 0.5);
        ++cnt;
      }
    const Eigen::Vector3d centre = origin_ + res_ * (c.cast<double>() + Eigen::Vector3d::Constant(0.5));
    path.push_back(centre + (cnt ? 0.5 * res_ / cnt : 0.0) * mean);
    if (d == 0.0) break;
    // The first strictly lower neighbour label in offset order; a neighbour is settled only as
    // far as needed to tell whether it beats the best so far.
    Eigen::Vector3i best(-1, -1, -1);
    double bestD = d;
    for (const Eigen::Vector3i& o : offsets().d) {
      const double dn = settle(c + o, bestD);
      if (dn < bestD) {
        bestD = dn;
        best = c + o;
      }
    }
    if (best.x() < 0) break;  // cannot happen on a shortest-path field; guards against rounding
    c = best;
    d = bestD;
  }
  return path;
}

}  // namespace morphplan
