#pragma once
// An occupancy octree as few axis-aligned boxes, for drawing: occupied leaves -> unit cells of a
// grid -> greedy merge into boxes (x runs, then equal runs across y, then equal rectangles
// across z). Thin walls collapse to a few boxes each, so a 144k-leaf building scan draws as one
// instanced mesh of tens of thousands of boxes.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace octomap {
class OcTree;
}

namespace morphplan {

/** A box of grid cells, inclusive cell indices (world box: [x0, x1 + 1] * cell, ...). */
struct CellBox {
  int x0, y0, z0, x1, y1, z1;
};

/** The merged boxes of a tree. */
struct OctreeBoxes {
  /** The tree's resolution and the grid cell the boxes are counted in (resolution * 2^k), m. */
  double resolution = 0.0, cell = 0.0;
  /** Occupied leaves of the tree. */
  std::size_t occupiedLeaves = 0;
  /** Boxes covering exactly the occupied cells, disjoint. */
  std::vector<CellBox> boxes;
};

/** Occupied cells of size `cell` (a power-of-two multiple of the resolution) as sorted, unique
 *  packed keys (packCell); false when more than `maxCells` would be needed (large pruned
 *  leaves expand into many cells). */
bool occupiedCells(const octomap::OcTree& tree, double cell, std::size_t maxCells,
                   std::vector<std::uint64_t>& cells);

/** Key of cell (x, y, z), |x|, |y|, |z| < 2^20; keys sort by z, then y, then x. */
std::uint64_t packCell(long x, long y, long z);

/** Greedy merge of sorted unique packed cells into disjoint boxes covering exactly them. */
std::vector<CellBox> mergeCells(const std::vector<std::uint64_t>& cells);

/** The tree's occupied space as at most `maxBoxes` boxes where possible: the finest grid (the
 *  resolution, then doubling up to 2^8 times) whose merge fits; the coarsest tried otherwise. */
OctreeBoxes octreeBoxes(const octomap::OcTree& tree, std::size_t maxBoxes);

}  // namespace morphplan
