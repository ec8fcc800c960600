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

}  // namespace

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
  // voxelRange clamps to the grid, so the box is read directly.
  const float top = field.maxVoxelDistance(Eigen::Vector3i(x0, y0, z0), Eigen::Vector3i(x1, y1, z1));
  return std::max(est, static_cast<double>(top));
}

// The 26 block offsets (z fastest, (0, 0, 0) skipped) and their Euclidean step lengths.
void blockSteps(double res, int offs[26][3], float step[26]) {
  int m = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        offs[m][0] = dx;
        offs[m][1] = dy;
        offs[m][2] = dz;
        step[m] = static_cast<float>(res * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)));
        ++m;
      }
}

}  // namespace

void GuideDistanceField::build(const DistanceField& field, const Bounds& bounds, const Eigen::Vector3d& goal,
                               double resolution, double minClearance, double tolerance,
                               const GuideCostModel& costs) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(resolution > 0.0)) throw InputError("guide_resolution_m", "must be positive");
  const double cellRes = resolution;
  res_ = 2.0 * cellRes;
  diag_ = std::sqrt(3.0) * res_;
  origin_ = bounds.min;
  const Eigen::Vector3d size = bounds.size();
  Eigen::Vector3i cells;
  for (int k = 0; k < 3; ++k) {
    cells[k] = std::max(1, static_cast<int>(std::ceil(size[k] / cellRes - 1e-9)));
    dims_[k] = (cells[k] + 1) / 2;
  }
  const std::size_t n = static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();
  if (n > 20000000) throw InputError("guide_resolution_m", "guide grid over 160 M cells");
  constexpr float kInf = std::numeric_limits<float>::infinity();
  dist_.assign(n, kInf);
  clear_.assign(n, -kInf);
  mask_.assign(n, 0);
  std::vector<float> factor(n, 1.0f);
  open_ = 0;
  openBlocks(field, cells, cellRes, minClearance - tolerance, costs, factor);
  Eigen::Vector3i g;
  if (cellOf(goal, g)) propagate(index(g.x(), g.y(), g.z()), factor);
  buildTimeS_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void GuideDistanceField::openBlocks(const DistanceField& field, const Eigen::Vector3i& cells, double cellRes,
                                    double threshold, const GuideCostModel& costs,
                                    std::vector<float>& factor) {
  const double sqrt3 = std::sqrt(3.0);
  // Reach of a cell's estimate above the field at its centre: voxels within a quarter cell of
  // the centre, or the nearest voxel.
  const double cellReach = 0.25 * sqrt3 * cellRes + 0.5 * sqrt3 * field.resolution();
  const double blockHalfDiag = 0.5 * diag_, cellCentreOffset = 0.5 * sqrt3 * cellRes;
  const bool penalised = costs.penaltyWeight > 0.0 && costs.rHi > costs.rLo;
  auto stepFactor = [&](double est) {
    if (!penalised) return 1.0;
    const double r = std::clamp(est - costs.margin, costs.rLo, costs.rHi);
    if (r >= costs.rMax) return 1.0;
    const double e = (r - costs.rMax) / costs.rMax;
    return 1.0 + costs.penaltyWeight * e * e;
  };
  for (int bx = 0; bx < dims_.x(); ++bx)
    for (int by = 0; by < dims_.y(); ++by)
      for (int bz = 0; bz < dims_.z(); ++bz) {
        const std::size_t bi = static_cast<std::size_t>(index(bx, by, bz));
        // Bits of the cells that exist (an odd cell count leaves the last blocks half full).
        unsigned char exist = 0;
        for (int l = 0; l < 8; ++l) {
          const int cx = 2 * bx + (l >> 2), cy = 2 * by + ((l >> 1) & 1), cz = 2 * bz + (l & 1);
          if (cx < cells.x() && cy < cells.y() && cz < cells.z()) exist |= static_cast<unsigned char>(1 << l);
        }
        const Eigen::Vector3d bc = origin_ + res_ * Eigen::Vector3d(bx + 0.5, by + 0.5, bz + 0.5);
        const double dB = field.distance(bc);
        // The field is 1-Lipschitz: a block clear by more than its half-diagonal is open
        // everywhere; one far below cannot hold an open cell.
        if (dB - blockHalfDiag >= threshold) {
          mask_[bi] = exist;
          clear_[bi] = static_cast<float>(dB);
          factor[bi] = static_cast<float>(stepFactor(dB - blockHalfDiag));
          open_ += static_cast<std::size_t>(__builtin_popcount(exist));
          continue;
        }
        if (dB + cellCentreOffset + cellReach < threshold) continue;
        double best = -std::numeric_limits<double>::infinity();
        unsigned char m = 0;
        for (int l = 0; l < 8; ++l) {
          if (!(exist >> l & 1)) continue;
          const Eigen::Vector3d c =
              origin_ + cellRes * Eigen::Vector3d(2 * bx + (l >> 2) + 0.5, 2 * by + ((l >> 1) & 1) + 0.5,
                                                  2 * bz + (l & 1) + 0.5);
          const double est = cellEstimate(field, c, cellRes, threshold, cellReach);
          if (est >= threshold) {
            m |= static_cast<unsigned char>(1 << l);
            best = std::max(best, est);
            ++open_;
          }
        }
        mask_[bi] = m;
        if (m) {
          clear_[bi] = static_cast<float>(best);
          factor[bi] = static_cast<float>(stepFactor(best));
        }
      }
}

void GuideDistanceField::propagate(int gi, std::vector<float>& factor) {
  // The 26 block offsets, their Euclidean step lengths, and which cells of a neighbour in that
  // direction touch (26-adjacency) each mask of cells of this block.
  int offs[26][3];
  float step[26];
  blockSteps(res_, offs, step);
  const TouchTable& tt = touchTable();
  // Dial's bucket queue with buckets one block wide: every step costs at least one block
  // (factor >= 1), so a block popped from bucket k can only improve blocks in later buckets,
  // and each bucket is final when it is reached (exact Dijkstra without a heap).
  const double invRes = 1.0 / res_;
  std::vector<std::vector<int>> buckets(1);
  dist_[static_cast<std::size_t>(gi)] = 0.0f;
  if (mask_[static_cast<std::size_t>(gi)] == 0) {  // the goal is feasible even if its cells are not
    mask_[static_cast<std::size_t>(gi)] = 0xFF;
    factor[static_cast<std::size_t>(gi)] = 1.0f;
  }
  buckets[0].push_back(gi);
  const int nx = dims_.x(), nz = dims_.z(), ny = dims_.y(), nyz = ny * nz;
  int delta[26];
  for (int k = 0; k < 26; ++k) delta[k] = (offs[k][0] * ny + offs[k][1]) * nz + offs[k][2];
  // Raw pointers: the bucket pushes would otherwise make the compiler reload the members.
  float* dist = dist_.data();
  const unsigned char* mask = mask_.data();
  const float* fac = factor.data();
  std::vector<unsigned char> borderFlags(dist_.size(), 0);
  for (int bx = 0; bx < nx; ++bx)
    for (int by = 0; by < ny; ++by)
      for (int bz = 0; bz < nz; ++bz)
        if (bx == 0 || by == 0 || bz == 0 || bx == nx - 1 || by == ny - 1 || bz == nz - 1)
          borderFlags[static_cast<std::size_t>(index(bx, by, bz))] = 1;
  const unsigned char* border = borderFlags.data();
  const unsigned char(*touch)[256] = tt.touch;
  for (std::size_t b = 0; b < buckets.size(); ++b) {
    // Indexed, not by reference: a push may grow `buckets` and move its elements.
    for (std::size_t q = 0; q < buckets[b].size(); ++q) {
      const int i = buckets[b][q];
      const float d = dist[i];
      if (static_cast<std::size_t>(d * invRes) != b) continue;  // stale entry
      const unsigned char mi = mask[i];
      // Interior blocks skip the per-neighbour bounds test (and the index divisions).
      const bool interior = !border[i];
      int ix = 0, iy = 0, iz = 0;
      if (!interior) {
        ix = i / nyz;
        iy = (i / nz) % ny;
        iz = i % nz;
      }
      for (int k = 0; k < 26; ++k) {
        if (!interior) {
          const int jx = ix + offs[k][0], jy = iy + offs[k][1], jz = iz + offs[k][2];
          if (jx < 0 || jy < 0 || jz < 0 || jx >= nx || jy >= ny || jz >= nz) continue;
        }
        const int j = i + delta[k];
        if (!(touch[k][mi] & mask[j])) continue;
        const float nd = d + step[k] * fac[j];
        if (nd < dist[j]) {
          dist[j] = nd;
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

bool GuideDistanceField::cellOf(const Eigen::Vector3d& p, Eigen::Vector3i& c) const {
  for (int k = 0; k < 3; ++k) {
    const double f = std::floor((p[k] - origin_[k]) / res_);
    if (!(f >= 0.0) || f >= dims_[k]) {
      // Points on the max face belong to the last cell.
      if (f == dims_[k] && p[k] - origin_[k] <= dims_[k] * res_ + 1e-9) {
        c[k] = dims_[k] - 1;
        continue;
      }
      return false;
    }
    c[k] = static_cast<int>(f);
  }
  return true;
}

Eigen::Vector3d GuideDistanceField::centre(int i) const {
  const int nz = dims_.z(), ny = dims_.y();
  const int ix = i / (ny * nz), iy = (i / nz) % ny, iz = i % nz;
  return origin_ + res_ * Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5);
}

double GuideDistanceField::cellDistance(int ix, int iy, int iz) const {
  if (ix < 0 || iy < 0 || iz < 0 || ix >= dims_.x() || iy >= dims_.y() || iz >= dims_.z() || dist_.empty())
    return std::numeric_limits<double>::infinity();
  return dist_[static_cast<std::size_t>(index(ix, iy, iz))];
}

double GuideDistanceField::cellClearance(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  if (clear_.empty() || !cellOf(p, c)) return -std::numeric_limits<double>::infinity();
  return clear_[static_cast<std::size_t>(index(c.x(), c.y(), c.z()))];  // -inf when closed
}

double GuideDistanceField::distance(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  if (dist_.empty() || !cellOf(p, c)) return -1.0;
  const float d = dist_[static_cast<std::size_t>(index(c.x(), c.y(), c.z()))];
  if (!std::isfinite(d)) return -1.0;
  return std::max(0.0, static_cast<double>(d) - diag_);
}

std::vector<Eigen::Vector3d> GuideDistanceField::descentPath(const Eigen::Vector3d& p) const {
  std::vector<Eigen::Vector3d> path;
  Eigen::Vector3i c;
  if (dist_.empty() || !cellOf(p, c)) return path;
  int i = index(c.x(), c.y(), c.z());
  if (!std::isfinite(dist_[static_cast<std::size_t>(i)])) return path;
  const std::size_t guard = dist_.size();
  while (path.size() < guard) {
    const unsigned char mk = mask_[static_cast<std::size_t>(i)];
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int cnt = 0;
    for (int l = 0; l < 8; ++l)
      if (mk >> l & 1) {
        mean += Eigen::Vector3d((l >> 2) - 0.5, ((l >> 1) & 1) - 0.5, (l & 1) - 0.5);
        ++cnt;
      }
    path.push_back(centre(i) + (cnt ? 0.5 * res_ / cnt : 0.0) * mean);
    const float d = dist_[static_cast<std::size_t>(i)];
    if (d == 0.0f) break;
    const int nz = dims_.z(), ny = dims_.y();
    const int ix = i / (ny * nz), iy = (i / nz) % ny, iz = i % nz;
    int best = -1;
    float bestD = d;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int jx = ix + dx, jy = iy + dy, jz = iz + dz;
          if (jx < 0 || jy < 0 || jz < 0 || jx >= dims_.x() || jy >= ny || jz >= nz) continue;
          const int j = index(jx, jy, jz);
          if (dist_[static_cast<std::size_t>(j)] < bestD) {
            bestD = dist_[static_cast<std::size_t>(j)];
            best = j;
          }
        }
    if (best < 0) break;  // cannot happen on a Dijkstra field; guards against rounding
    i = best;
  }
  return path;
}

}  // namespace morphplan
