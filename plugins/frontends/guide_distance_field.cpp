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

// Block coordinates packed into one key (21 bits per axis; build() keeps the grid within).
constexpr int kAxisBits = 21;
std::uint64_t pack(const Eigen::Vector3i& c) {
  return static_cast<std::uint64_t>(c.x()) << (2 * kAxisBits) | static_cast<std::uint64_t>(c.y()) << kAxisBits |
         static_cast<std::uint64_t>(c.z());
}
Eigen::Vector3i unpack(std::uint64_t id) {
  constexpr std::uint64_t m = (std::uint64_t{1} << kAxisBits) - 1;
  return Eigen::Vector3i(static_cast<int>(id >> (2 * kAxisBits)), static_cast<int>(id >> kAxisBits & m),
                         static_cast<int>(id & m));
}

// Scale of the heuristic below the grid distance. The margin it leaves per step (0.2 % of a
// block) exceeds the float rounding of a label below 16 000 m, so the heuristic stays consistent
// in the labels' own arithmetic and every settled label is exact.
constexpr double kHeuristicScale = 0.998;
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
    if (!(c < static_cast<double>(1 << kAxisBits))) throw InputError("guide_resolution_m", "guide grid too fine");
    cells[k] = static_cast<int>(c);
    blocks *= (cells[k] + 1) / 2;
  }
  if (blocks > kMaxBlocks) throw InputError("guide_resolution_m", "guide grid over 8 G cells");
  blocks_.reset(field, origin_, cells, cellRes, minClearance - tolerance, costs);
  for (int k = 0; k < 26; ++k) step_[k] = static_cast<float>(res_ * offsets().d[k].cast<double>().norm());
  queue_ = {};
  settled_ = queueCapacity_ = 0;
  buildTimeS_ = 0.0;
  valid_ = true;
  aimed_ = start && cellOf(*start, target_);
  Eigen::Vector3i g;
  if (cellOf(goal, g)) {
    GuideBlock& b = blocks_.at(g.x(), g.y(), g.z());
    if (b.mask == 0) {  // the goal is feasible even if its cells are not
      b.mask = 0xFF;
      b.factor = 1.0f;
    }
    b.dist = 0.0f;
    queue_.push(Entry{towardsStart(g), 0.0f, pack(g)});
  }
  if (aimed_) settle(target_);
  buildTimeS_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double GuideDistanceField::towardsStart(const Eigen::Vector3i& c) const {
  if (!aimed_) return 0.0;
  int a[3] = {std::abs(c.x() - target_.x()), std::abs(c.y() - target_.y()), std::abs(c.z() - target_.z())};
  std::sort(a, a + 3);  // a[0] <= a[1] <= a[2]
  static const double sqrt2 = std::sqrt(2.0), sqrt3 = std::sqrt(3.0);
  return kHeuristicScale * res_ * (sqrt3 * a[0] + sqrt2 * (a[1] - a[0]) + (a[2] - a[1]));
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
  const Eigen::Vector3i c = unpack(e.id);
  GuideBlock& u = blocks_.at(c.x(), c.y(), c.z());
  if (u.settled() || e.g != u.dist) return;  // stale entry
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
      queue_.push(Entry{nd + towardsStart(n), nd, pack(n)});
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

double GuideDistanceField::cellDistance(int ix, int iy, int iz) const { return settle(Eigen::Vector3i(ix, iy, iz)); }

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
