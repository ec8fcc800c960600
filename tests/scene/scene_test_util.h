#pragma once
// Helpers of the scene tests: voxel grids read back from an octree, free runs measured on it,
// and a breadth-first search for a disc robot (files and scenes come from tests/factory/).
#include <octomap/OcTree.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <queue>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/scene.h"
#include "tests/factory/files.h"

namespace morphplan::test {

/** Every occupied voxel at the finest depth, as OctoMap keys (pruned leaves expanded). */
inline std::set<std::array<std::uint16_t, 3>> occupiedKeys(const octomap::OcTree& tree) {
  std::set<std::array<std::uint16_t, 3>> keys;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const int span = 1 << (tree.getTreeDepth() - it.getDepth());
    const octomap::OcTreeKey k = it.getIndexKey();
    for (int a = 0; a < span; ++a)
      for (int b = 0; b < span; ++b)
        for (int c = 0; c < span; ++c)
          keys.insert({static_cast<std::uint16_t>(k[0] + a), static_cast<std::uint16_t>(k[1] + b),
                       static_cast<std::uint16_t>(k[2] + c)});
  }
  return keys;
}

inline bool occupiedAt(const octomap::OcTree& tree, const Eigen::Vector3d& p) {
  const octomap::OcTreeNode* n = tree.search(p.x(), p.y(), p.z());
  return n && tree.isNodeOccupied(n);
}

/** Length of the run of free voxels through p along `axis` (in voxels x resolution). */
inline double freeRun(const octomap::OcTree& tree, const Eigen::Vector3d& p, int axis, int maxSteps = 1000) {
  const double res = tree.getResolution();
  if (occupiedAt(tree, p)) return 0.0;
  const double base = std::floor(p[axis] / res);
  int lo = 0, hi = 0;
  auto at = [&](int i) {
    Eigen::Vector3d q = p;
    q[axis] = (base + i + 0.5) * res;
    return q;
  };
  while (hi < maxSteps && !occupiedAt(tree, at(hi + 1))) ++hi;
  while (lo > -maxSteps && !occupiedAt(tree, at(lo - 1))) --lo;
  return (hi - lo + 1) * res;
}

/** Dense occupancy grid of the octree over bounds (cells = voxels). */
struct VoxelGrid {
  Eigen::Vector3i lo, n;  // index of the first cell (floor(min / res)) and cell counts
  double res = 0.1;
  std::vector<char> occ;
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n.y() + j) * n.x() + i;
  }
  bool inside(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < n.x() && j < n.y() && k < n.z();
  }
  Eigen::Vector3d centre(int i, int j, int k) const {
    return Eigen::Vector3d((lo.x() + i + 0.5) * res, (lo.y() + j + 0.5) * res, (lo.z() + k + 0.5) * res);
  }
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / res)) - lo.x(),
                           static_cast<int>(std::floor(p.y() / res)) - lo.y(),
                           static_cast<int>(std::floor(p.z() / res)) - lo.z());
  }
};

inline VoxelGrid voxelGrid(const octomap::OcTree& tree, const Bounds& b) {
  VoxelGrid g;
  g.res = tree.getResolution();
  for (int a = 0; a < 3; ++a) {
    g.lo[a] = static_cast<int>(std::floor(b.min[a] / g.res + 1e-6));
    g.n[a] = static_cast<int>(std::ceil(b.max[a] / g.res - 1e-6)) - g.lo[a];
  }
  g.occ.assign(static_cast<std::size_t>(g.n.prod()), 0);
  for (const auto& k : occupiedKeys(tree)) {
    const int i = k[0] - 32768 - g.lo.x(), j = k[1] - 32768 - g.lo.y(), kk = k[2] - 32768 - g.lo.z();
    if (g.inside(i, j, kk)) g.occ[g.index(i, j, kk)] = 1;
  }
  return g;
}

/** Cells where a vertical disc robot (radius r, height one voxel layer) centred on the cell
 *  centre touches no occupied voxel (exact square-vs-circle test) and stays in the grid. */
inline std::vector<char> discFree(const VoxelGrid& g, double r) {
  std::vector<std::pair<int, int>> offsets;
  const int m = static_cast<int>(std::ceil(r / g.res)) + 1;
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b) {
      const double dx = std::max(std::abs(a) * g.res - 0.5 * g.res, 0.0);
      const double dy = std::max(std::abs(b) * g.res - 0.5 * g.res, 0.0);
      if (dx * dx + dy * dy < r * r) offsets.emplace_back(a, b);
    }
  const int edge = static_cast<int>(std::ceil(r / g.res - 0.5));  // keep the disc inside the bounds
  std::vector<char> free(g.occ.size(), 0);
  for (int k = 0; k < g.n.z(); ++k)
    for (int j = edge; j < g.n.y() - edge; ++j)
      for (int i = edge; i < g.n.x() - edge; ++i) {
        bool ok = true;
        for (const auto& [a, b] : offsets) {
          const int ii = i + a, jj = j + b;
          if (g.inside(ii, jj, k) && g.occ[g.index(ii, jj, k)]) {
            ok = false;
            break;
          }
        }
        free[g.index(i, j, k)] = ok;
      }
  return free;
}

/** 6-connected BFS over `free` cells; true when goal is reached from start. */
inline bool reachable(const VoxelGrid& g, const std::vector<char>& free, const Eigen::Vector3i& s,
                      const Eigen::Vector3i& t) {
  if (!g.inside(s.x(), s.y(), s.z()) || !g.inside(t.x(), t.y(), t.z())) return false;
  if (!free[g.index(s.x(), s.y(), s.z())] || !free[g.index(t.x(), t.y(), t.z())]) return false;
  std::vector<char> seen(free.size(), 0);
  std::queue<Eigen::Vector3i> q;
  q.push(s);
  seen[g.index(s.x(), s.y(), s.z())] = 1;
  const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  while (!q.empty()) {
    const Eigen::Vector3i c = q.front();
    q.pop();
    if (c == t) return true;
    for (const auto& dd : d) {
      const Eigen::Vector3i n(c.x() + dd[0], c.y() + dd[1], c.z() + dd[2]);
      if (!g.inside(n.x(), n.y(), n.z())) continue;
      const std::size_t id = g.index(n.x(), n.y(), n.z());
      if (seen[id] || !free[id]) continue;
      seen[id] = 1;
      q.push(n);
    }
  }
  return false;
}

}  // namespace morphplan::test
