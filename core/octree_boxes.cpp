#include "core/octree_boxes.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

namespace morphplan {
namespace {

constexpr int kOffset = 1 << 20;
constexpr std::uint64_t kMask = (1u << 21) - 1;

}  // namespace

std::uint64_t packCell(long x, long y, long z) {
  return (static_cast<std::uint64_t>(z + kOffset) << 42) | (static_cast<std::uint64_t>(y + kOffset) << 21) |
         static_cast<std::uint64_t>(x + kOffset);
}

bool occupiedCells(const octomap::OcTree& tree, double cell, std::size_t maxCells,
                   std::vector<std::uint64_t>& cells) {
  cells.clear();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = it.getSize() / 2.0;
    const octomap::point3d c = it.getCoordinate();
    long lo[3], n[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = static_cast<long>(std::floor((c(k) - half) / cell + 1e-6));
      const long hi = static_cast<long>(std::ceil((c(k) + half) / cell - 1e-6));
      n[k] = std::max(1L, hi - lo[k]);
    }
    if (cells.size() + static_cast<std::size_t>(n[0] * n[1] * n[2]) > maxCells) return false;
    for (long z = 0; z < n[2]; ++z)
      for (long y = 0; y < n[1]; ++y)
        for (long x = 0; x < n[0]; ++x) cells.push_back(packCell(lo[0] + x, lo[1] + y, lo[2] + z));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return true;
}

std::vector<CellBox> mergeCells(const std::vector<std::uint64_t>& cells) {
  auto unpack = [](std::uint64_t key, int& x, int& y, int& z) {
    x = static_cast<int>(key & kMask) - kOffset;
    y = static_cast<int>((key >> 21) & kMask) - kOffset;
    z = static_cast<int>(key >> 42) - kOffset;
  };
  // x runs, in (z, y) order because the keys sort that way.
  std::vector<CellBox> runs;
  for (std::uint64_t key : cells) {
    int x, y, z;
    unpack(key, x, y, z);
    if (!runs.empty() && runs.back().z0 == z && runs.back().y0 == y && runs.back().x1 == x - 1)
      runs.back().x1 = x;
    else
      runs.push_back({x, y, z, x, y, z});
  }
  // Equal runs on consecutive y rows (same z) join.
  std::vector<CellBox> slabs;
  std::unordered_map<std::uint64_t, std::size_t> open;  // (x0, x1) -> slab index, for the current z
  int currentZ = 0;
  bool first = true;
  for (const CellBox& run : runs) {
    if (first || run.z0 != currentZ) {
      open.clear();
      currentZ = run.z0;
      first = false;
    }
    const std::uint64_t key =
        (static_cast<std::uint64_t>(run.x0 + kOffset) << 32) | static_cast<std::uint64_t>(run.x1 + kOffset);
    auto found = open.find(key);
    if (found != open.end() && slabs[found->second].y1 == run.y0 - 1) {
      slabs[found->second].y1 = run.y0;
    } else {
      open[key] = slabs.size();
      slabs.push_back(run);
    }
  }
  // Equal rectangles on consecutive z layers join.
  std::sort(slabs.begin(), slabs.end(), [](const CellBox& a, const CellBox& b) {
    return std::tie(a.x0, a.x1, a.y0, a.y1, a.z0) < std::tie(b.x0, b.x1, b.y0, b.y1, b.z0);
  });
  std::vector<CellBox> boxes;
  for (const CellBox& s : slabs) {
    if (!boxes.empty()) {
      CellBox& b = boxes.back();
      if (b.x0 == s.x0 && b.x1 == s.x1 && b.y0 == s.y0 && b.y1 == s.y1 && b.z1 == s.z0 - 1) {
        b.z1 = s.z1;
        continue;
      }
    }
    boxes.push_back(s);
  }
  return boxes;
}

OctreeBoxes octreeBoxes(const octomap::OcTree& tree, std::size_t maxBoxes) {
  OctreeBoxes out;
  out.resolution = tree.getResolution();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it)) ++out.occupiedLeaves;
  std::vector<std::uint64_t> cells;
  out.cell = out.resolution;
  double cell = out.resolution;
  for (int level = 0; level <= 8; ++level, cell *= 2.0) {
    if (!occupiedCells(tree, cell, 8'000'000, cells)) continue;
    out.boxes = mergeCells(cells);
    // The cell the boxes are counted in (when no grid fits, the coarsest one tried).
    out.cell = cell;
    if (out.boxes.size() <= maxBoxes) break;
  }
  return out;
}

}  // namespace morphplan
