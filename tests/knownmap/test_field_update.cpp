// DistanceField::update against a full rebuild of the same octree, voxel by voxel and at every
// cell midpoint (so the tile aprons are compared too), after random voxel flips.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <random>
#include <stdexcept>

#include "collision/distance_field.h"
#include "core/errors.h"
#include "tests/knownmap/knownmap_test_util.h"

namespace morphplan::test {
namespace {

struct FlipCase {
  int tileVoxels;
  std::int64_t eagerVoxels;  // 0: lazy tiles
  double maxDistance;
};

class FieldUpdate : public ::testing::TestWithParam<FlipCase> {};

// Flips random voxels (single ones and small boxes) of a tree, updates the field over the box
// of the flips, and compares with a field built afresh from the edited tree.
TEST_P(FieldUpdate, RandomFlipsEqualFullRebuild) {
  const FlipCase c = GetParam();
  const double res = 0.1;
  Bounds bounds;
  bounds.min = {0.0, 0.0, 0.0};
  bounds.max = {4.0, 2.6, 1.8};
  octomap::OcTree tree(res);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto randomPoint = [&] {
    return Eigen::Vector3d(-0.1 + 4.2 * u(rng), -0.1 + 2.8 * u(rng), -0.1 + 2.0 * u(rng));
  };
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector3d p = randomPoint();
    tree.updateNode(p.x(), p.y(), p.z(), true);
  }
  DistanceFieldOptions options;
  options.maxDistance = c.maxDistance;
  options.tileVoxels = c.tileVoxels;
  options.eagerVoxels = c.eagerVoxels;
  DistanceFieldOptions updatable = options;
  updatable.updatable = true;
  DistanceField field(tree, bounds, res, updatable);
  if (c.eagerVoxels == 0)  // compute some tiles lazily before the first update, leave the rest
    for (int i = 0; i < 20; ++i) field.distance(randomPoint());
  std::size_t occupiedFlips = 0, freeFlips = 0;
  for (int round = 0; round < 25; ++round) {
    // A box of 1 to 3 voxels per axis, all set to one random state.
    const Eigen::Vector3i lo = field.voxelIndex(randomPoint());
    const Eigen::Vector3i size(1 + static_cast<int>(u(rng) * 3), 1 + static_cast<int>(u(rng) * 3),
                               1 + static_cast<int>(u(rng) * 3));
    const bool occupied = u(rng) < 0.5;
    for (int x = 0; x < size.x(); ++x)
      for (int y = 0; y < size.y(); ++y)
        for (int z = 0; z < size.z(); ++z) {
          const Eigen::Vector3d p = field.voxelCentre(lo.x() + x, lo.y() + y, lo.z() + z);
          const octomap::OcTreeNode* before = tree.search(p.x(), p.y(), p.z());
          const bool was = before && tree.isNodeOccupied(before);
          if (was == occupied) continue;
          (occupied ? occupiedFlips : freeFlips)++;
          tree.setNodeValue(p.x(), p.y(), p.z(),
                            occupied ? tree.getClampingThresMaxLog() : tree.getClampingThresMinLog());
        }
    VoxelBox box;
    box.lo = lo;
    box.dims = size;
    field.update(tree, box);
    const DistanceField full(tree, bounds, res, options);
    ASSERT_EQ(fieldDifferences(field, full), 0u) << "round " << round;
    ASSERT_EQ(field.occupiedVoxelCount(), full.occupiedVoxelCount()) << "round " << round;
  }
  // The rounds did flip voxels both ways (else the comparison would prove little).
  EXPECT_GT(occupiedFlips, 10u);
  EXPECT_GT(freeFlips, 0u);
}

INSTANTIATE_TEST_SUITE_P(Tiles, FieldUpdate,
                         ::testing::Values(FlipCase{32, 8'000'000, 2.0}, FlipCase{8, 8'000'000, 0.5},
                                           FlipCase{8, 0, 0.5}, FlipCase{16, 0, 1.0}));

TEST(FieldUpdate, NeedsAnUpdatableSeparableFieldWithoutCache) {
  octomap::OcTree tree(0.1);
  tree.updateNode(0.55, 0.55, 0.55, true);
  Bounds bounds;
  bounds.max = {1.0, 1.0, 1.0};
  DistanceField plain(tree, bounds, 0.1, 1.0);
  VoxelBox box;
  box.dims = {1, 1, 1};
  EXPECT_THROW(plain.update(tree, box), std::logic_error);
  DistanceFieldOptions options;
  options.updatable = true;
  options.method = EdtMethod::DynamicEdt3d;
  EXPECT_THROW(DistanceField(tree, bounds, 0.1, options), InputError);
  options.method = EdtMethod::Separable;
  options.cacheDir = "/tmp";
  EXPECT_THROW(DistanceField(tree, bounds, 0.1, options), InputError);
}

}  // namespace
}  // namespace morphplan::test
