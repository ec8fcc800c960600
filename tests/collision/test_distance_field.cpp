// DistanceField against a brute-force oracle, finite differences and known geometry.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "collision/distance_field.h"
#include "collision_test_util.h"
#include "core/errors.h"

namespace morphplan {
namespace {

using test::addBox;

// Distance from p to the axis-aligned box [lo, hi] (0 inside).
double boxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

struct Voxels {
  std::vector<Eigen::Vector3d> occupied, free;
};

// Every voxel of the field's grid, classified by asking the octree directly.
Voxels classify(const octomap::OcTree& tree, const DistanceField& field) {
  Voxels v;
  const auto& n = field.dimensions();
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z) {
        const Eigen::Vector3d c = field.voxelCentre(x, y, z);
        const auto* node = tree.search(c.x(), c.y(), c.z());
        (node && tree.isNodeOccupied(node) ? v.occupied : v.free).push_back(c);
      }
  return v;
}

// Signed distance to the union of occupied voxel boxes (negative inside: minus the distance
// to the nearest free voxel box).
double oracle(const Voxels& v, const Eigen::Vector3d& p, double res) {
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * res);
  bool inside = false;
  double out = 1e9;
  for (const auto& c : v.occupied) {
    const double d = boxDistance(p, c - half, c + half);
    if (d == 0.0) inside = true;
    out = std::min(out, d);
  }
  if (!inside) return out;
  double in = 1e9;
  for (const auto& c : v.free) in = std::min(in, boxDistance(p, c - half, c + half));
  return -in;
}

octomap::OcTree randomBoxes(std::uint32_t seed, int count) {
  octomap::OcTree tree(0.1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 3.0), size(0.1, 0.6), zpos(0.0, 2.0);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d lo(pos(rng), pos(rng), zpos(rng));
    addBox(tree, lo, lo + Eigen::Vector3d(size(rng), size(rng), size(rng)));
  }
  return tree;
}

class DistanceFieldMethod : public ::testing::TestWithParam<EdtMethod> {};

TEST_P(DistanceFieldMethod, MatchesBruteForceOracleWithinOneVoxel) {
  const octomap::OcTree tree = randomBoxes(7, 25);
  Bounds bounds;
  bounds.min = Eigen::Vector3d(0, 0, 0);
  bounds.max = Eigen::Vector3d(3, 3, 2);
  const DistanceField field(tree, bounds, 0.1, 2.0, GetParam());
  const Voxels voxels = classify(tree, field);
  ASSERT_GT(voxels.occupied.size(), 200u);
  EXPECT_EQ(field.occupiedVoxelCount(), voxels.occupied.size());

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 3.0), uz(0.0, 2.0);
  int inside = 0;
  double worst = 0.0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(ux(rng), ux(rng), uz(rng));
    const double expected = oracle(voxels, p, 0.1);
    const double got = field.distance(p);
    if (expected < 0) ++inside;
    worst = std::max(worst, std::abs(got - expected));
    EXPECT_NEAR(got, expected, 0.1) << "at " << p.transpose();
  }
  EXPECT_GT(inside, 10);  // the oracle comparison covered the inside too
  RecordProperty("worst_error_m", std::to_string(worst));
}

// At voxel centres the transforms are distances between centres: compare exactly.
TEST_P(DistanceFieldMethod, VoxelCentresMatchCentreToCentreDistances) {
  const octomap::OcTree tree = randomBoxes(13, 15);
  Bounds bounds;
  bounds.min = Eigen::Vector3d(0, 0, 0);
  bounds.max = Eigen::Vector3d(3, 3, 2);
  const DistanceField field(tree, bounds, 0.1, 2.0, GetParam());
  const Voxels voxels = classify(tree, field);
  std::mt19937 rng(17);
  const auto& n = field.dimensions();
  int exact = 0;
  for (int i = 0; i < 400; ++i) {
    const int x = std::uniform_int_distribution<int>(0, n.x() - 1)(rng);
    const int y = std::uniform_int_distribution<int>(0, n.y() - 1)(rng);
    const int z = std::uniform_int_distribution<int>(0, n.z() - 1)(rng);
    const Eigen::Vector3d c = field.voxelCentre(x, y, z);
    const bool occupied = field.voxelOccupied(x, y, z);
    double nearest = 1e9;
    for (const auto& o : occupied ? voxels.free : voxels.occupied)
      nearest = std::min(nearest, (o - c).norm());
    const double expected = occupied ? -std::min(2.0, nearest - 0.05) : std::min(2.0, nearest - 0.05);
    if (std::abs(field.voxelDistance(x, y, z) - expected) < 1e-5) ++exact;
    // DynamicEDT3D propagates distances and may overestimate slightly; the separable one is exact.
    EXPECT_NEAR(field.voxelDistance(x, y, z), expected, GetParam() == EdtMethod::Separable ? 1e-5 : 0.03);
  }
  EXPECT_GT(exact, 380);
}

INSTANTIATE_TEST_SUITE_P(Methods, DistanceFieldMethod,
                         ::testing::Values(EdtMethod::Separable, EdtMethod::DynamicEdt3d),
                         [](const auto& param_info) {
                           return param_info.param == EdtMethod::Separable ? std::string("Separable")
                                                                           : std::string("DynamicEdt3d");
                         });

TEST(DistanceField, GradientMatchesCentralDifferences) {
  const octomap::OcTree tree = randomBoxes(3, 20);
  Bounds bounds;
  bounds.min = Eigen::Vector3d(0, 0, 0);
  bounds.max = Eigen::Vector3d(3, 3, 2);
  const DistanceField field(tree, bounds, 0.1);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.0, 3.0), uz(0.0, 2.0);
  int tested = 0, nonZero = 0;
  while (tested < 300) {
    const Eigen::Vector3d p(ux(rng), ux(rng), uz(rng));
    // Stay away from the cell boundaries (voxel centres), where the interpolant has kinks.
    const Eigen::Vector3d f = (p - field.origin()) / field.resolution();
    const Eigen::Vector3d frac = f - f.array().floor().matrix();
    if ((frac.array() < 0.05).any() || (frac.array() > 0.95).any()) continue;
    ++tested;
    Eigen::Vector3d g;
    const double d = field.distance(p, g);
    EXPECT_DOUBLE_EQ(d, field.distance(p));
    const double h = 1e-4;
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[a] = h;
      const double fd = (field.distance(p + e) - field.distance(p - e)) / (2 * h);
      EXPECT_NEAR(g[a], fd, 2e-3) << "axis " << a << " at " << p.transpose();
    }
    if (g.norm() > 0.5) ++nonZero;
  }
  EXPECT_GT(nonZero, 100);  // not a saturated, flat field
}

TEST(DistanceField, NegativeInsidePositiveOutsideZeroOnFaces) {
  const Scene scene = test::roomScene();
  const auto field = DistanceField::fromScene(scene);
  // Every voxel centre's sign follows the octree's occupancy.
  const auto& n = field->dimensions();
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z) {
        const Eigen::Vector3d c = field->voxelCentre(x, y, z);
        const auto* node = scene.octree->search(c.x(), c.y(), c.z());
        const bool occupied = node && scene.octree->isNodeOccupied(node);
        ASSERT_EQ(field->voxelDistance(x, y, z) < 0.0, occupied) << c.transpose();
      }
  // The wall occupies x in [2.0, 2.2]: middle is inside, faces are the zero level set.
  EXPECT_LT(field->distance({2.1, 1.0, 1.0}), -0.04);
  EXPECT_NEAR(field->distance({2.0, 1.0, 1.0}), 0.0, 1e-6);
  EXPECT_NEAR(field->distance({2.2, 1.0, 1.0}), 0.0, 1e-6);
  // In the open, the distance to the wall face, within the transform's half-voxel rounding.
  EXPECT_NEAR(field->distance({1.5, 1.0, 1.0}), 0.5, 1e-6);
  Eigen::Vector3d g;
  field->distance({1.52, 1.0, 1.0}, g);
  EXPECT_NEAR(g.x(), -1.0, 1e-6);  // pointing away from the wall
  // Deep inside a thick obstacle the field keeps decreasing.
  octomap::OcTree block(0.1);
  addBox(block, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  Bounds bounds;
  bounds.min = Eigen::Vector3d(-0.5, -0.5, -0.5);
  bounds.max = Eigen::Vector3d(1.5, 1.5, 1.5);
  const DistanceField solid(block, bounds, 0.1);
  EXPECT_NEAR(solid.distance({0.55, 0.55, 0.55}), -0.45, 1e-5);  // 5 cells to the nearest free voxel
  EXPECT_LT(solid.distance({0.55, 0.55, 0.55}), solid.distance({0.25, 0.55, 0.55}));
}

TEST(DistanceField, OutsideGridIsMaxDistanceWithZeroGradient) {
  const Scene scene = test::roomScene();
  const DistanceField field(*scene.octree, scene.bounds, 0.1, 1.5);
  Eigen::Vector3d g(1, 1, 1);
  EXPECT_EQ(field.distance({10.0, 1.0, 1.0}, g), 1.5);
  EXPECT_EQ(g, Eigen::Vector3d::Zero());
  EXPECT_EQ(field.distance({std::nan(""), 1.0, 1.0}), 1.5);
  EXPECT_FALSE(field.interpolates({-0.2, 1.0, 1.0}));
  // The padding voxel lets the whole bounds interpolate.
  EXPECT_TRUE(field.interpolates({0.0, 0.0, 0.0}));
  EXPECT_TRUE(field.interpolates({4.0, 4.0, 2.0}));
  // Saturation in open space.
  octomap::OcTree empty(0.1);
  addBox(empty, {0.0, 0.0, 0.0}, {0.1, 0.1, 0.1});
  Bounds big;
  big.min = Eigen::Vector3d(0, 0, 0);
  big.max = Eigen::Vector3d(4, 4, 4);
  const DistanceField sparse(empty, big, 0.1, 1.0);
  EXPECT_DOUBLE_EQ(sparse.distance({3.0, 3.0, 3.0}), 1.0);
}

TEST(DistanceField, CoarserResolutionKeepsObstacles) {
  // A thin 0.1 m wall must survive a 0.2 m field (conservative rasterisation).
  octomap::OcTree tree(0.1);
  addBox(tree, {1.0, 0.0, 0.0}, {1.1, 2.0, 2.0});
  Bounds bounds;
  bounds.min = Eigen::Vector3d(0, 0, 0);
  bounds.max = Eigen::Vector3d(2, 2, 2);
  const DistanceField field(tree, bounds, 0.2);
  EXPECT_LT(field.distance({1.05, 1.0, 1.0}), 0.11);
  EXPECT_GT(field.occupiedVoxelCount(), 50u);
  EXPECT_NEAR(field.distance({0.3, 1.0, 1.0}), 0.7, 0.2);
}

TEST(DistanceField, RejectsBadInput) {
  octomap::OcTree tree(0.1);
  Bounds bounds;
  bounds.max = Eigen::Vector3d(1, 1, 1);
  EXPECT_THROW(DistanceField(tree, bounds, 0.0), InputError);
  EXPECT_THROW(DistanceField(tree, bounds, 0.1, -1.0), InputError);
  Bounds flat;
  flat.max = Eigen::Vector3d(1, 0, 1);
  EXPECT_THROW(DistanceField(tree, flat, 0.1), InputError);
}

}  // namespace
}  // namespace morphplan

namespace morphplan {
namespace {

// What `morphplan check` relies on: a field over a sub-box (same global voxel grid) equals
// the whole field wherever every voxel within maxDistance is inside the sub-box.
TEST(DistanceField, LocalFieldEqualsFullFieldAwayFromItsEdges) {
  const octomap::OcTree tree = randomBoxes(21, 40);
  Bounds all;
  all.min = Eigen::Vector3d(0, 0, 0);
  all.max = Eigen::Vector3d(3, 3, 2);
  const double maxD = 0.5;
  const DistanceField full(tree, all, 0.1, maxD);
  Bounds local;
  local.min = Eigen::Vector3d(0.83, 0.61, 0.0);
  local.max = Eigen::Vector3d(2.47, 2.9, 1.7);
  const DistanceField part(tree, local, 0.1, maxD);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d lo = local.min.array() + maxD + 0.1, hi = local.max.array() - maxD - 0.1;
  int compared = 0;
  for (int i = 0; i < 500; ++i) {
    Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    p.z() = 0.0 + 1.1 * u(rng);  // the sub-box shares the bottom edge with the full one
    Eigen::Vector3d g1, g2;
    ASSERT_FLOAT_EQ(part.distance(p, g1), full.distance(p, g2)) << p.transpose();
    ASSERT_TRUE(g1.isApprox(g2) || (g1 - g2).norm() < 1e-9);
    ++compared;
  }
  EXPECT_EQ(compared, 500);
}

}  // namespace
}  // namespace morphplan
