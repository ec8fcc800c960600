// Octree -> merged boxes (core/octree_boxes.h): the boxes are disjoint and cover exactly the
// occupied cells, solid blocks merge into one box, and a map too large for the box budget is
// coarsened to a grid whose cell the result reports.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <set>
#include <tuple>

#include "core/octree_boxes.h"

namespace morphplan {
namespace {

using Cell = std::tuple<long, long, long>;

// Occupies the voxels (indices at the tree's resolution) and returns them.
std::set<Cell> occupy(octomap::OcTree& tree, const std::vector<Cell>& cells) {
  const double res = tree.getResolution();
  for (const auto& [x, y, z] : cells)
    tree.updateNode(octomap::point3d(static_cast<float>((x + 0.5) * res), static_cast<float>((y + 0.5) * res),
                                     static_cast<float>((z + 0.5) * res)),
                    true);
  tree.updateInnerOccupancy();
  return {cells.begin(), cells.end()};
}

// The cells the boxes cover, each counted once; `overlaps` counts cells covered twice.
std::set<Cell> covered(const std::vector<CellBox>& boxes, int& overlaps) {
  std::set<Cell> out;
  overlaps = 0;
  for (const CellBox& b : boxes)
    for (long z = b.z0; z <= b.z1; ++z)
      for (long y = b.y0; y <= b.y1; ++y)
        for (long x = b.x0; x <= b.x1; ++x)
          if (!out.insert({x, y, z}).second) ++overlaps;
  return out;
}

TEST(OctreeBoxes, BlocksMergeAndTheBoxesCoverExactlyTheOccupiedCells) {
  octomap::OcTree tree(0.1);
  std::vector<Cell> cells;
  for (long x = 3; x < 8; ++x)
    for (long y = -2; y < 1; ++y)
      for (long z = 0; z < 2; ++z) cells.emplace_back(x, y, z);  // a 5 x 3 x 2 block
  cells.emplace_back(-4, 6, 3);                                  // a lone voxel
  cells.emplace_back(10, 0, 0);                                  // an L: two voxels in x, one in y
  cells.emplace_back(11, 0, 0);
  cells.emplace_back(10, 1, 0);
  const std::set<Cell> expected = occupy(tree, cells);
  const OctreeBoxes map = octreeBoxes(tree, 1000);
  EXPECT_DOUBLE_EQ(map.resolution, 0.1);
  EXPECT_DOUBLE_EQ(map.cell, 0.1);
  EXPECT_GT(map.occupiedLeaves, 0u);
  int overlaps = 0;
  EXPECT_EQ(covered(map.boxes, overlaps), expected);
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(map.boxes.size(), 4u) << "block, lone voxel and the L's two boxes";
}

TEST(OctreeBoxes, PackedCellsSortByZThenYThenX) {
  EXPECT_LT(packCell(5, 5, 0), packCell(0, 0, 1));
  EXPECT_LT(packCell(5, 0, 1), packCell(0, 1, 1));
  EXPECT_LT(packCell(-3, 1, 1), packCell(2, 1, 1));
  const std::vector<std::uint64_t> run{packCell(-1, 0, 0), packCell(0, 0, 0), packCell(1, 0, 0)};
  const std::vector<CellBox> boxes = mergeCells(run);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].x0, -1);
  EXPECT_EQ(boxes[0].x1, 1);
}

TEST(OctreeBoxes, AMapOverTheBudgetIsCoarsenedAndStillCovered) {
  // A 3-D checkerboard merges into nothing at full resolution: one box per voxel.
  octomap::OcTree tree(0.1);
  std::vector<Cell> cells;
  for (long x = 0; x < 8; ++x)
    for (long y = 0; y < 8; ++y)
      for (long z = 0; z < 4; ++z)
        if ((x + y + z) % 2 == 0) cells.emplace_back(x, y, z);
  occupy(tree, cells);
  const OctreeBoxes fine = octreeBoxes(tree, 1000);
  EXPECT_EQ(fine.boxes.size(), cells.size());
  for (std::size_t budget : {std::size_t{100}, std::size_t{1}}) {
    const OctreeBoxes coarse = octreeBoxes(tree, budget);
    EXPECT_GT(coarse.cell, coarse.resolution) << budget;
    const double levels = std::log2(coarse.cell / coarse.resolution);
    EXPECT_NEAR(levels, std::round(levels), 1e-9) << "cell = resolution * 2^k";
    if (budget == 100) {
      EXPECT_LE(coarse.boxes.size(), budget);
    }
    // Every occupied voxel centre lies in a box of the reported cell size.
    int overlaps = 0;
    const std::set<Cell> coarseCells = covered(coarse.boxes, overlaps);
    EXPECT_EQ(overlaps, 0);
    for (const auto& [x, y, z] : cells) {
      const Cell c{static_cast<long>(std::floor((x + 0.5) * 0.1 / coarse.cell)),
                   static_cast<long>(std::floor((y + 0.5) * 0.1 / coarse.cell)),
                   static_cast<long>(std::floor((z + 0.5) * 0.1 / coarse.cell))};
      EXPECT_TRUE(coarseCells.count(c)) << budget << ": voxel " << x << ", " << y << ", " << z;
    }
  }
}

}  // namespace
}  // namespace morphplan
