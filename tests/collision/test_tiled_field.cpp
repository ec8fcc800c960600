// The tiled, lazily computed field against the whole-grid transform (bit for bit), a brute
// force oracle of centre distances, several threads, and the memory limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "collision/distance_field.h"
#include "collision_test_util.h"
#include "core/errors.h"

namespace morphplan {
namespace {

using test::addBox;

// Random boxes in a 6 x 5 x 3 m world at 0.1 m, some thick (insides deeper than the
// saturation distance), some thin, several crossing tile boundaries.
octomap::OcTree randomWorld(std::uint32_t seed) {
  octomap::OcTree tree(0.1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> px(0.0, 6.0), py(0.0, 5.0), pz(0.0, 3.0), size(0.1, 1.2);
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d lo(px(rng), py(rng), pz(rng));
    addBox(tree, lo, lo + Eigen::Vector3d(size(rng), size(rng), size(rng)));
  }
  addBox(tree, {0.5, 0.5, 0.0}, {5.5, 4.5, 0.3});  // a floor slab
  return tree;
}

Bounds worldBounds() {
  Bounds b;
  b.min = Eigen::Vector3d(0, 0, 0);
  b.max = Eigen::Vector3d(6, 5, 3);
  return b;
}

DistanceFieldOptions lazyOptions(int tile, double maxDistance = 0.8) {
  DistanceFieldOptions o;
  o.maxDistance = maxDistance;
  o.tileVoxels = tile;
  o.eagerVoxels = 0;  // every tile on first query
  return o;
}

DistanceFieldOptions wholeOptions(double maxDistance = 0.8) {
  DistanceFieldOptions o;
  o.maxDistance = maxDistance;
  o.eagerVoxels = std::int64_t{1} << 40;
  return o;
}

bool sameBits(double a, double b) {
  const float fa = static_cast<float>(a), fb = static_cast<float>(b);
  return std::memcmp(&fa, &fb, sizeof(float)) == 0;
}

// Every voxel of two fields is the same float.
void expectSameVoxels(const DistanceField& a, const DistanceField& b) {
  ASSERT_EQ(a.dimensions(), b.dimensions());
  const auto& n = a.dimensions();
  std::size_t differ = 0;
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z)
        if (!sameBits(a.voxelDistance(x, y, z), b.voxelDistance(x, y, z))) ++differ;
  EXPECT_EQ(differ, 0u);
}

class TiledField : public ::testing::TestWithParam<int> {};

// Saturation 0.8 m = 8 voxels at 0.1 m, so small tiles (8, 16) have halos wider than themselves
// and the grid has many tile boundaries; the lazy field must match the whole-grid one exactly.
TEST_P(TiledField, LazyTilesAreBitIdenticalToTheWholeGrid) {
  for (std::uint32_t seed : {3u, 4u}) {
    const octomap::OcTree tree = randomWorld(seed);
    const DistanceField whole(tree, worldBounds(), 0.1, wholeOptions());
    const DistanceField lazy(tree, worldBounds(), 0.1, lazyOptions(GetParam()));
    EXPECT_EQ(lazy.tilesReady(), 0u);
    EXPECT_GE(lazy.tileCount(), 8u);
    expectSameVoxels(whole, lazy);
    EXPECT_EQ(lazy.tilesReady(), lazy.tileCount());
    EXPECT_EQ(whole.occupiedVoxelCount(), lazy.occupiedVoxelCount());
  }
}

// Queries exactly on and next to tile boundaries (where a cell's corners come from the apron).
TEST_P(TiledField, QueriesAtTileBoundariesMatchTheWholeGrid) {
  const octomap::OcTree tree = randomWorld(5);
  const DistanceField whole(tree, worldBounds(), 0.1, wholeOptions());
  const DistanceField lazy(tree, worldBounds(), 0.1, lazyOptions(GetParam()));
  const int edge = GetParam();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto& n = whole.dimensions();
  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    Eigen::Vector3d f;
    for (int a = 0; a < 3; ++a) {
      // A boundary plane, then within one voxel of it (either side, or exactly on it).
      const int planes = (n[a] - 2) / edge;
      const int k = std::uniform_int_distribution<int>(1, std::max(1, planes))(rng) * edge;
      const double off = (i % 5 == 0) ? 0.0 : (u(rng) * 2.0 - 1.0);
      f[a] = std::clamp(k + off, 0.0, n[a] - 1.001);
    }
    const Eigen::Vector3d p = whole.origin() + f * whole.resolution();
    Eigen::Vector3d g1, g2;
    const double d1 = whole.distance(p, g1), d2 = lazy.distance(p, g2);
    ASSERT_EQ(d1, d2) << "at " << p.transpose();
    ASSERT_EQ(g1, g2) << "at " << p.transpose();
    ASSERT_EQ(whole.distance(p), lazy.distance(p));
    ++checked;
  }
  EXPECT_EQ(checked, 4000);
  EXPECT_LT(lazy.tilesReady(), lazy.tileCount());  // boundary queries did not touch every tile
}

INSTANTIATE_TEST_SUITE_P(TileSizes, TiledField, ::testing::Values(8, 16, 32));

// The bounded transform against brute force: every sampled voxel centre carries
// +-min(maxD, nearest centre of the other class - res/2), in both the whole and lazy fields.
TEST(TiledField, BoundedTransformMatchesBruteForceCentreDistances) {
  const octomap::OcTree tree = randomWorld(6);
  const DistanceField whole(tree, worldBounds(), 0.1, wholeOptions());
  const DistanceField lazy(tree, worldBounds(), 0.1, lazyOptions(16));
  const auto& n = whole.dimensions();
  std::vector<Eigen::Vector3i> occ, freeV;
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z) {
        const Eigen::Vector3d c = whole.voxelCentre(x, y, z);
        const auto* node = tree.search(c.x(), c.y(), c.z());
        (node && tree.isNodeOccupied(node) ? occ : freeV).emplace_back(x, y, z);
      }
  ASSERT_GT(occ.size(), 1000u);
  std::mt19937 rng(21);
  int saturated = 0, inside = 0;
  for (int i = 0; i < 600; ++i) {
    const Eigen::Vector3i v(std::uniform_int_distribution<int>(0, n.x() - 1)(rng),
                            std::uniform_int_distribution<int>(0, n.y() - 1)(rng),
                            std::uniform_int_distribution<int>(0, n.z() - 1)(rng));
    const bool occupied = whole.voxelOccupied(v.x(), v.y(), v.z());
    long best = std::numeric_limits<long>::max();
    for (const auto& o : occupied ? freeV : occ)
      best = std::min(best, static_cast<long>((o - v).squaredNorm()));
    const double d = std::min(0.8, (std::sqrt(static_cast<double>(best)) - 0.5) * 0.1);
    const float expected = static_cast<float>(occupied ? -d : d);
    if (d == 0.8) ++saturated;
    if (occupied) ++inside;
    EXPECT_EQ(static_cast<float>(whole.voxelDistance(v.x(), v.y(), v.z())), expected) << v.transpose();
    EXPECT_EQ(static_cast<float>(lazy.voxelDistance(v.x(), v.y(), v.z())), expected) << v.transpose();
  }
  EXPECT_GT(saturated, 20);  // the cap was exercised
  EXPECT_GT(inside, 20);
}

// The two methods agree: dynamicEDT3D within its known small overestimates, exactly on most
// voxels (the brute-force test above pins the separable one).
TEST(TiledField, SeparableAndDynamicEdt3dAgree) {
  const octomap::OcTree tree = randomWorld(7);
  DistanceFieldOptions dyn = wholeOptions();
  dyn.method = EdtMethod::DynamicEdt3d;
  const DistanceField a(tree, worldBounds(), 0.1, wholeOptions());
  const DistanceField b(tree, worldBounds(), 0.1, dyn);
  const auto& n = a.dimensions();
  std::size_t same = 0, total = 0;
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z, ++total) {
        const double va = a.voxelDistance(x, y, z), vb = b.voxelDistance(x, y, z);
        same += va == vb;
        ASSERT_NEAR(va, vb, 0.03);
      }
  EXPECT_GT(same, total * 9 / 10);
}

// Several threads query one shared lazy field at once; every answer equals the whole grid's.
TEST(TiledField, ConcurrentLazyQueriesAreExact) {
  const octomap::OcTree tree = randomWorld(8);
  const DistanceField whole(tree, worldBounds(), 0.1, wholeOptions());
  const DistanceField lazy(tree, worldBounds(), 0.1, lazyOptions(8));
  std::vector<int> bad(4, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      std::mt19937 rng(100 + k);
      std::uniform_real_distribution<double> ux(0.0, 6.0), uy(0.0, 5.0), uz(0.0, 3.0);
      for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
        if (whole.distance(p) != lazy.distance(p)) ++bad[k];
      }
    });
  for (auto& t : threads) t.join();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(bad[k], 0) << "thread " << k;
  EXPECT_GT(lazy.tilesReady(), lazy.tileCount() / 2);
}

// A lazy field allocates only the tiles queried; far-away tiles share one constant tile.
TEST(TiledField, AllocatesOnlyWhatIsQueried) {
  octomap::OcTree tree(0.1);
  addBox(tree, {1.0, 1.0, 0.0}, {1.5, 1.5, 1.0});
  Bounds b;
  b.min = Eigen::Vector3d(0, 0, 0);
  b.max = Eigen::Vector3d(40, 40, 3);
  const DistanceField lazy(tree, b, 0.1, lazyOptions(32, 2.0));
  const std::size_t before = lazy.allocatedBytes();
  const double wholeBytes = 4.0 * lazy.dimensions().cast<double>().prod();
  EXPECT_LT(static_cast<double>(before), 0.05 * wholeBytes);
  EXPECT_LT(lazy.distance(Eigen::Vector3d(1.7, 1.2, 0.5)), 0.25);  // near the box
  EXPECT_EQ(lazy.distance(Eigen::Vector3d(30, 30, 1.5)), 2.0);     // far: constant tile
  EXPECT_EQ(lazy.tilesReady(), 2u);
  EXPECT_LT(static_cast<double>(lazy.allocatedBytes()), 0.05 * wholeBytes);
  EXPECT_GT(lazy.allocatedBytes(), before);
  EXPECT_GT(lazy.buildTimeS(), 0.0);
}

TEST(TiledField, MemoryLimitIsAClearInputError) {
  const octomap::OcTree tree = randomWorld(3);
  DistanceFieldOptions o = wholeOptions();
  o.memoryLimitBytes = 1 << 20;
  try {
    const DistanceField f(tree, worldBounds(), 0.1, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "distance field");
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
  }
  o.tileVoxels = 12;
  EXPECT_THROW(DistanceField(tree, worldBounds(), 0.1, o), InputError);
}

}  // namespace
}  // namespace morphplan
