#include "pipeline/global_guide.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>
#include <utility>

#include "core/errors.h"

namespace morphplan {

GlobalGuide::GlobalGuide(const Bounds& bounds, double resolution, double inflationM)
    : bounds_(bounds), resolution_(resolution) {
  if (!(resolution > 0.0)) throw InputError("guide", "resolution must be > 0");
  for (int i = 0; i < 3; ++i)
    dims_[i] = std::max(1, static_cast<int>(std::ceil((bounds.max[i] - bounds.min[i]) / resolution - 1e-9)));
  const std::size_t n = static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();
  occupied_.assign(n, 0);
  blockCount_.assign(n, 0);
  // Cells whose centre lies within the inflation of a voxel's centre (plus half a voxel, so a
  // body centre anywhere in an unblocked cell stays about that far from the voxel).
  const int k = static_cast<int>(std::ceil(inflationM / resolution));
  const double reach = inflationM + 0.5 * resolution;
  for (int dx = -k; dx <= k; ++dx)
    for (int dy = -k; dy <= k; ++dy)
      for (int dz = -k; dz <= k; ++dz)
        if (resolution * std::sqrt(double(dx * dx + dy * dy + dz * dz)) <= reach)
          kernel_.emplace_back(dx, dy, dz);
  // The faces of the bounds block like walls: a body centre nearer than the inflation would
  // leave them (a collision everywhere in morphplan).
  for (int x = 0; x < dims_.x(); ++x)
    for (int y = 0; y < dims_.y(); ++y)
      for (int z = 0; z < dims_.z(); ++z) {
        const Eigen::Vector3d c = centre({x, y, z});
        const double face = std::min((c - bounds.min).minCoeff(), (bounds.max - c).minCoeff());
        if (face < inflationM) blockCount_[index({x, y, z})] = 1;
      }
}

void GlobalGuide::setKnowledge(std::function<bool(const Eigen::Vector3d&)> knownFree,
                               double unknownCostFactor) {
  if (!(unknownCostFactor >= 1.0)) throw InputError("guide", "unknown cost factor must be >= 1");
  knownFree_ = std::move(knownFree);
  unknownCostFactor_ = unknownCostFactor;
}

std::int64_t GlobalGuide::index(const Eigen::Vector3i& c) const {
  return (static_cast<std::int64_t>(c.x()) * dims_.y() + c.y()) * dims_.z() + c.z();
}

Eigen::Vector3i GlobalGuide::cellOf(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  for (int i = 0; i < 3; ++i) c[i] = static_cast<int>(std::floor((p[i] - bounds_.min[i]) / resolution_));
  return c;
}

bool GlobalGuide::inside(const Eigen::Vector3i& c) const {
  return (c.array() >= 0).all() && (c.array() < dims_.array()).all();
}

Eigen::Vector3d GlobalGuide::centre(const Eigen::Vector3i& c) const {
  return bounds_.min + (c.cast<double>().array() + 0.5).matrix() * resolution_;
}

Eigen::Vector3d GlobalGuide::voxelCentre(const Eigen::Vector3d& p) const {
  return centre(cellOf(p));
}

bool GlobalGuide::markOccupied(const Eigen::Vector3d& p) {
  const Eigen::Vector3i c = cellOf(p);
  if (!inside(c) || occupied_[index(c)]) return false;
  occupied_[index(c)] = 1;
  ++occupiedCount_;
  for (const Eigen::Vector3i& d : kernel_) {
    const Eigen::Vector3i q = c + d;
    if (inside(q)) {
      std::uint16_t& count = blockCount_[index(q)];
      if (count < 65535) ++count;
    }
  }
  return true;
}

bool GlobalGuide::blocked(const Eigen::Vector3d& p) const {
  const Eigen::Vector3i c = cellOf(p);
  return !inside(c) || blockCount_[index(c)] > 0;
}

std::optional<Eigen::Vector3i> GlobalGuide::nearestFree(const Eigen::Vector3i& c) const {
  if (inside(c) && blockCount_[index(c)] == 0) return c;
  const int k = std::max(1, static_cast<int>(std::ceil(0.5 / resolution_)));
  std::optional<Eigen::Vector3i> best;
  int bestD2 = 0;
  for (int dx = -k; dx <= k; ++dx)
    for (int dy = -k; dy <= k; ++dy)
      for (int dz = -k; dz <= k; ++dz) {
        const Eigen::Vector3i q = c + Eigen::Vector3i(dx, dy, dz);
        const int d2 = dx * dx + dy * dy + dz * dz;
        if (d2 > k * k || !inside(q) || blockCount_[index(q)] > 0) continue;
        if (!best || d2 < bestD2) best = q, bestD2 = d2;  // first in loop order on ties
      }
  return best;
}

std::optional<std::vector<Eigen::Vector3d>> GlobalGuide::path(const Eigen::Vector3d& start,
                                                              const Eigen::Vector3d& goal,
                                                              std::size_t maxExpansions) const {
  const auto s = nearestFree(cellOf(start));
  const auto g = nearestFree(cellOf(goal));
  if (!s || !g) return std::nullopt;
  struct Node {
    double g;
    std::int64_t parent;
    bool closed;
  };
  std::unordered_map<std::int64_t, Node> nodes;
  using Item = std::pair<double, std::int64_t>;  // (f, index): ties broken by index (deterministic)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto h = [&](const Eigen::Vector3i& c) { return (c - *g).cast<double>().norm() * resolution_; };
  auto cellFromIndex = [&](std::int64_t i) {
    const int z = static_cast<int>(i % dims_.z());
    const std::int64_t xy = i / dims_.z();
    return Eigen::Vector3i(static_cast<int>(xy / dims_.y()), static_cast<int>(xy % dims_.y()), z);
  };
  const std::int64_t si = index(*s), gi = index(*g);
  nodes[si] = {0.0, -1, false};
  // Weighted A* (the heuristic counts twice): a guide needs a good path, not the shortest, and
  // in a 3-D corridor of walls plain A* floods every cell before each wall.
  // With unknown steps dearer, the heuristic is scaled alike, or the search floods the unknown
  // space (the remaining way is mostly unknown).
  const double kWeight = 2.0 * (knownFree_ ? unknownCostFactor_ : 1.0);
  open.emplace(kWeight * h(*s), si);
  std::size_t expansions = 0;
  bool found = false;
  while (!open.empty() && expansions < maxExpansions) {
    const auto [f, i] = open.top();
    open.pop();
    Node& n = nodes[i];
    if (n.closed) continue;
    n.closed = true;
    ++expansions;
    if (i == gi) {
      found = true;
      break;
    }
    const Eigen::Vector3i c = cellFromIndex(i);
    const double gc = n.g;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Eigen::Vector3i q = c + Eigen::Vector3i(dx, dy, dz);
          if (!inside(q) || blockCount_[index(q)] > 0) continue;
          const double step = resolution_ * std::sqrt(double(dx * dx + dy * dy + dz * dz));
          const double cost = gc + (knownFree_ && !knownFree_(centre(q)) ? unknownCostFactor_ * step : step);
          const std::int64_t qi = index(q);
          auto it = nodes.find(qi);
          if (it != nodes.end() && (it->second.closed || it->second.g <= cost)) continue;
          nodes[qi] = {cost, i, false};
          open.emplace(cost + kWeight * h(q), qi);
        }
  }
  if (!found) return std::nullopt;
  std::vector<Eigen::Vector3d> cells;
  for (std::int64_t i = gi; i != -1; i = nodes[i].parent) cells.push_back(centre(cellFromIndex(i)));
  std::reverse(cells.begin(), cells.end());
  cells.front() = start;
  if (cells.size() == 1)
    cells.push_back(goal);
  else
    cells.back() = goal;
  return cells;
}

std::optional<LocalGoal> pickLocalGoal(const std::vector<Eigen::Vector3d>& guidePath, double horizonM,
                                       double rLow, double rHigh,
                                       const std::function<bool(const Eigen::Vector3d&)>& knownFree,
                                       const std::function<bool(const Eigen::Vector3d&, double)>& fits,
                                       double stepM, int radiusSteps) {
  // Walk forwards to the horizon or the edge of the known free space, then back to the first
  // (i.e. farthest) point where the body fits: far cheaper than testing every point.
  std::vector<Eigen::Vector3d> walkedPoints;
  bool reachedEnd = true;
  double walked = 0.0;
  for (std::size_t i = 0; i + 1 < guidePath.size() && reachedEnd; ++i) {
    const Eigen::Vector3d a = guidePath[i], b = guidePath[i + 1];
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / stepM)));
    for (int k = (i == 0 ? 0 : 1); k <= n; ++k) {
      const Eigen::Vector3d p = a + (b - a) * (double(k) / n);
      if (walked + len * k / n > horizonM || !knownFree(p)) {
        reachedEnd = false;
        break;
      }
      walkedPoints.push_back(p);
    }
    walked += len;
  }
  for (std::size_t j = walkedPoints.size(); j-- > 0;) {
    for (int k = 0; k <= radiusSteps; ++k) {
      const double r = radiusSteps > 0 ? rHigh - (rHigh - rLow) * k / radiusSteps : rHigh;
      if (fits(walkedPoints[j], r))
        return LocalGoal{walkedPoints[j], r, reachedEnd && j + 1 == walkedPoints.size()};
    }
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> firstNotKnownFree(const std::vector<Eigen::Vector3d>& guidePath,
                                                 double horizonM,
                                                 const std::function<bool(const Eigen::Vector3d&)>& knownFree,
                                                 double stepM) {
  double walked = 0.0;
  for (std::size_t i = 0; i + 1 < guidePath.size(); ++i) {
    const Eigen::Vector3d a = guidePath[i], b = guidePath[i + 1];
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / stepM)));
    for (int k = (i == 0 ? 0 : 1); k <= n; ++k) {
      if (walked + len * k / n > horizonM) return std::nullopt;
      const Eigen::Vector3d p = a + (b - a) * (double(k) / n);
      if (!knownFree(p)) return p;
    }
    walked += len;
  }
  return std::nullopt;
}

}  // namespace morphplan
