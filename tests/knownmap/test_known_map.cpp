// KnownMap: knowledge after scans, the pessimistic view in the field and in FCL, the
// incremental field against a full rebuild, the prior, known fraction and determinism.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <random>
#include <set>
#include <tuple>

#include "collision/known_map.h"
#include "core/errors.h"
#include "tests/knownmap/knownmap_test_util.h"

namespace morphplan::test {
namespace {

Bounds box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Bounds b;
  b.min = lo;
  b.max = hi;
  return b;
}

const Bounds kRoom = box({0.0, 0.0, 0.0}, {6.0, 4.0, 2.0});

// Every grid voxel: the map's own knowledge grid equals the probabilistic tree, and the
// planning tree, the field and the rule "unknown inside the bounds or observed occupied" agree.
void expectViewsAgree(const KnownMap& map, const Bounds& bounds) {
  const DistanceField& field = *map.field();
  const octomap::OcTree& planning = *map.planningScene()->octree;
  const Eigen::Vector3i n = field.dimensions();
  std::size_t mismatches = 0;
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z) {
        const Eigen::Vector3d c = field.voxelCentre(x, y, z);
        const VoxelKnowledge k = map.knowledge(c);
        const bool expected =
            k == VoxelKnowledge::Occupied || (k == VoxelKnowledge::Unknown && bounds.contains(c));
        const octomap::OcTreeNode* node = planning.search(c.x(), c.y(), c.z());
        const bool inTree = node && planning.isNodeOccupied(node);
        mismatches += map.voxelKnowledge(x, y, z) != k;
        mismatches += map.planningOccupied(x, y, z) != expected;
        mismatches += inTree != expected;
        mismatches += field.voxelOccupied(x, y, z) != expected;
      }
  EXPECT_EQ(mismatches, 0u);
}

TEST(KnownMap, IncrementalFieldEqualsFullRebuildAfterRandomScans) {
  const Bounds bounds = box({0.0, 0.0, 0.0}, {4.0, 3.0, 1.6});
  KnownMap map(bounds, 0.1, 1.0, BodyShape{});
  std::mt19937_64 rng(11);
  std::vector<VoxelKnowledge> before(map.field()->dimensions().prod());
  std::size_t occupiedToFree = 0, freeToOccupied = 0;
  const Eigen::Vector3i n = map.field()->dimensions();
  for (int s = 0; s < 30; ++s) {
    const Scan scan = randomScan(rng, {0.3, 0.3, 0.3}, {3.7, 2.7, 1.3}, 400, 1.5);
    const MapUpdateStats stats = insert(map, scan);
    EXPECT_EQ(stats.rays, scan.hits.size() + scan.freeEnds.size());
    const DistanceField full(*map.planningScene()->octree, bounds, 0.1, 1.0);
    ASSERT_EQ(fieldDifferences(*map.field(), full), 0u) << "scan " << s;
    ASSERT_EQ(map.field()->occupiedVoxelCount(), full.occupiedVoxelCount());
    std::size_t i = 0, newlyOccupied = 0, newlyFree = 0;
    for (int x = 0; x < n.x(); ++x)
      for (int y = 0; y < n.y(); ++y)
        for (int z = 0; z < n.z(); ++z, ++i) {
          const VoxelKnowledge k = map.voxelKnowledge(x, y, z);
          occupiedToFree += before[i] == VoxelKnowledge::Occupied && k == VoxelKnowledge::Free;
          freeToOccupied += before[i] == VoxelKnowledge::Free && k == VoxelKnowledge::Occupied;
          newlyOccupied += before[i] != k && k == VoxelKnowledge::Occupied;
          newlyFree += before[i] != k && k == VoxelKnowledge::Free;
          before[i] = k;
        }
    EXPECT_EQ(stats.newlyOccupied, newlyOccupied);
    EXPECT_EQ(stats.newlyFree, newlyFree);
  }
  expectViewsAgree(map, bounds);
  // The scans overlapped enough to flip known voxels both ways.
  EXPECT_GT(occupiedToFree, 0u);
  EXPECT_GT(freeToOccupied, 0u);
}

TEST(KnownMap, WallScanKnowledge) {
  KnownMap map(kRoom, 0.1, 1.0, BodyShape{});
  const Wall wall;  // face x = 3.0, y in [1, 3], z in [0.5, 1.5]
  const Eigen::Vector3d origin(1.02, 2.03, 1.01);
  const Scan scan = wallScan(origin, wall, 80.0, 50.0, 120, 60, 4.0);
  ASSERT_GT(scan.hits.size(), 1000u);
  ASSERT_GT(scan.freeEnds.size(), 500u);
  const MapUpdateStats stats = insert(map, scan);
  // Oracle: the distinct voxels of the hits (one hit each in a fresh map: occupied).
  std::set<std::tuple<int, int, int>> hitVoxels;
  for (const Eigen::Vector3d& p : scan.hits) {
    EXPECT_EQ(map.knowledge(p), VoxelKnowledge::Occupied);
    hitVoxels.emplace(static_cast<int>(std::floor(p.x() / 0.1)), static_cast<int>(std::floor(p.y() / 0.1)),
                      static_cast<int>(std::floor(p.z() / 0.1)));
  }
  EXPECT_EQ(stats.newlyOccupied, hitVoxels.size());
  EXPECT_TRUE(stats.changed);
  // Along every ray, points up to one voxel short of the end are free (unless a hit voxel)
  // within the map's grid (the voxels from floor(min / res) - 1 to floor(max / res) + 1); beyond
  // it nothing is inserted.
  std::size_t notFree = 0, outside = 0, outsideKnown = 0;
  const auto inGrid = [](const Eigen::Vector3d& p) {
    return (p.array() > kRoom.min.array() - 0.1).all() && (p.array() < kRoom.max.array() + 0.2).all();
  };
  const auto checkRay = [&](const Eigen::Vector3d& end, double length) {
    const Eigen::Vector3d d = (end - origin).normalized();
    for (double s = 0.05; s < length - 0.2; s += 0.05) {
      const Eigen::Vector3d p = origin + s * d;
      if (!inGrid(p)) {
        ++outside;
        outsideKnown += map.knowledge(p) != VoxelKnowledge::Unknown;
        continue;
      }
      if (hitVoxels.count({static_cast<int>(std::floor(p.x() / 0.1)),
                           static_cast<int>(std::floor(p.y() / 0.1)),
                           static_cast<int>(std::floor(p.z() / 0.1))}))
        continue;
      notFree += map.knowledge(p) != VoxelKnowledge::Free;
    }
  };
  for (const Eigen::Vector3d& p : scan.hits) checkRay(p, (p - origin).norm());
  for (const Eigen::Vector3d& p : scan.freeEnds) checkRay(p, 4.0);
  EXPECT_EQ(notFree, 0u);
  EXPECT_GT(outside, 100u);  // the 4 m rays leave the 6 x 4 x 2 m room
  EXPECT_EQ(outsideKnown, 0u);
  // Behind the wall, behind the sensor and beyond the range: never observed.
  EXPECT_EQ(map.knowledge({3.55, 2.0, 1.0}), VoxelKnowledge::Unknown);
  EXPECT_EQ(map.knowledge({0.45, 2.0, 1.0}), VoxelKnowledge::Unknown);
  EXPECT_EQ(map.knowledge({1.05, 2.05, 1.95}), VoxelKnowledge::Unknown);  // outside the 50 deg fan
  EXPECT_TRUE(map.observedOccupied({3.05, 2.05, 1.05}));
  EXPECT_FALSE(map.observedOccupied({3.55, 2.0, 1.0}));  // unknown does not block the guide
  // The changed box holds every hit and the sensor's neighbourhood.
  for (const Eigen::Vector3d& p : scan.hits)
    EXPECT_TRUE((p.array() >= stats.changedMin.array()).all() &&
                (p.array() <= stats.changedMax.array()).all());
  expectViewsAgree(map, kRoom);
}

TEST(KnownMap, UnknownCountsAsOccupiedInFieldAndFcl) {
  KnownMap map(kRoom, 0.1, 1.0, BodyShape{});
  EXPECT_EQ(map.knownFraction(), 0.0);
  BodyPose centre;
  centre.position = {3.0, 2.0, 1.0};
  centre.radius = 0.2;
  BodyPose elsewhere = centre;
  elsewhere.position = {5.0, 1.0, 1.0};
  EXPECT_TRUE(map.checker()->inCollision(centre));
  EXPECT_TRUE(map.checker()->inCollision(elsewhere));
  EXPECT_LT(map.field()->distance(centre.position), 0.0);
  EXPECT_LT(map.clearance()->clearance(centre.position, 0.2), 0.0);
  // Free rays in every direction carve a ball of 1.2 m around the centre, no hit.
  std::mt19937_64 rng(3);
  Scan scan = randomScan(rng, centre.position, centre.position, 4000, 1.2);
  scan.freeEnds.clear();
  for (const Eigen::Vector3d& p : scan.hits)
    scan.freeEnds.push_back(centre.position + 1.2 * (p - centre.position).normalized());
  scan.hits.clear();
  const MapUpdateStats stats = insert(map, scan);
  EXPECT_EQ(stats.newlyOccupied, 0u);
  EXPECT_GT(stats.newlyFree, 1000u);
  EXPECT_FALSE(map.checker()->inCollision(centre));
  EXPECT_TRUE(map.checker()->inCollision(elsewhere));  // still unknown
  EXPECT_GT(map.field()->distance(centre.position), 0.5);
  EXPECT_LT(map.field()->distance(elsewhere.position), 0.0);
  // A pose reaching out of the carved ball touches unknown space.
  BodyPose edge = centre;
  edge.position.x() += 1.1;
  EXPECT_TRUE(map.checker()->inCollision(edge));
  expectViewsAgree(map, kRoom);
}

// Known fraction: the brute-force count of known voxel centres inside the bounds.
// A voxel known free gets no further miss from later scans, so one hit makes it occupied again
// (OctoMap's plain insert would have it at three misses, and one hit would leave it free), and
// a known-occupied voxel still gets misses (three misses undo one hit, as in FclCheckerFollowsTheScans).
TEST(KnownMap, KnownFreeVoxelStaysOneHitFromOccupied) {
  KnownMap map(kRoom, 0.1, 1.0, BodyShape{});
  const Eigen::Vector3d origin(1.05, 2.05, 1.05), target(3.05, 2.05, 1.05);
  const std::vector<Eigen::Vector3d> none;
  for (int i = 0; i < 3; ++i) map.insertScan(origin, none, {origin + 4.0 * Eigen::Vector3d::UnitX()}, 4.0);
  ASSERT_EQ(map.knowledge(target), VoxelKnowledge::Free);
  const MapUpdateStats hit = map.insertScan(origin, {target}, none, 4.0);
  EXPECT_EQ(hit.newlyOccupied, 1u);
  EXPECT_EQ(map.knowledge(target), VoxelKnowledge::Occupied);
  EXPECT_EQ(map.knowledge({2.05, 2.05, 1.05}), VoxelKnowledge::Free);  // on the ray, before the return
  for (int i = 0; i < 3; ++i) map.insertScan(origin, none, {origin + 4.0 * Eigen::Vector3d::UnitX()}, 4.0);
  EXPECT_EQ(map.knowledge(target), VoxelKnowledge::Free);
  expectViewsAgree(map, kRoom);
}

TEST(KnownMap, KnownFractionCountsKnownVoxelsInsideTheBounds) {
  KnownMap map(kRoom, 0.1, 1.0, BodyShape{});
  std::mt19937_64 rng(5);
  for (int s = 0; s < 4; ++s) insert(map, randomScan(rng, {0.5, 0.5, 0.5}, {5.5, 3.5, 1.5}, 800, 2.5));
  std::size_t inside = 0, known = 0;
  for (double x = 0.05; x < 6.0; x += 0.1)
    for (double y = 0.05; y < 4.0; y += 0.1)
      for (double z = 0.05; z < 2.0; z += 0.1) {
        ++inside;
        known += map.octree()->search(x, y, z) != nullptr;
      }
  ASSERT_EQ(inside, 60u * 40u * 20u);
  EXPECT_GT(known, 0u);
  EXPECT_DOUBLE_EQ(map.knownFraction(), static_cast<double>(known) / static_cast<double>(inside));
}

// A full prior: every voxel of the bounds known, occupied exactly where the prior is.
TEST(KnownMap, FullPriorMakesTheBoundsKnown) {
  auto prior = std::make_shared<octomap::OcTree>(0.1);
  for (double y = 1.05; y < 3.0; y += 0.1)
    for (double z = 0.05; z < 2.0; z += 0.1) prior->updateNode(2.05, y, z, true);
  KnownMap map(kRoom, 0.1, 1.0, BodyShape{}, prior);
  EXPECT_EQ(map.knownFraction(), 1.0);
  std::size_t wrong = 0;
  for (double x = 0.05; x < 6.0; x += 0.1)
    for (double y = 0.05; y < 4.0; y += 0.1)
      for (double z = 0.05; z < 2.0; z += 0.1) {
        const octomap::OcTreeNode* node = prior->search(x, y, z);
        const bool occupied = node && prior->isNodeOccupied(node);
        wrong += map.knowledge({x, y, z}) != (occupied ? VoxelKnowledge::Occupied : VoxelKnowledge::Free);
      }
  EXPECT_EQ(wrong, 0u);
  // Padding outside the bounds stays unknown, and does not count as occupied.
  EXPECT_EQ(map.knowledge({-0.05, 2.0, 1.0}), VoxelKnowledge::Unknown);
  EXPECT_FALSE(map.planningOccupied(0, 20, 10));
  expectViewsAgree(map, kRoom);
}

// The checker handed out before a scan sees its result: a wall revealed in prior-known free
// space makes a pose collide; carving it again frees it. A fresh checker on the planning scene
// agrees on random poses.
TEST(KnownMap, FclCheckerFollowsTheScans) {
  KnownMap map(kRoom, 0.1, 1.0, BodyShape{}, std::make_shared<octomap::OcTree>(0.1));
  const std::shared_ptr<FclCollisionChecker> checker = map.checker();
  const DistanceFieldPtr field = map.field();
  BodyPose pose;
  pose.position = {2.9, 2.0, 1.0};
  pose.radius = 0.15;
  EXPECT_FALSE(checker->inCollision(pose));
  EXPECT_GT(field->distance(pose.position), 0.5);
  const Wall wall;
  const Eigen::Vector3d origin(1.02, 2.03, 1.01);
  const MapUpdateStats seen = insert(map, wallScan(origin, wall, 80.0, 50.0, 120, 60, 4.0));
  EXPECT_GT(seen.newlyOccupied, 100u);
  EXPECT_TRUE(checker->inCollision(pose));
  EXPECT_LT(field->distance(pose.position), 0.0 + 0.2);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto agree = [&] {
    const FclCollisionChecker fresh(*map.planningScene(), BodyShape{});
    std::size_t differ = 0, colliding = 0;
    for (int i = 0; i < 2000; ++i) {
      BodyPose p;
      p.position = {2.2 + 1.6 * u(rng), 0.5 + 3.0 * u(rng), 0.3 + 1.4 * u(rng)};
      p.radius = 0.1 + 0.1 * u(rng);
      const bool c = fresh.inCollision(p);
      colliding += c;
      differ += c != checker->inCollision(p);
    }
    EXPECT_EQ(differ, 0u);
    return colliding;
  };
  EXPECT_GT(agree(), 100u);
  // The wall moves away: rays now pass where it was (three misses undo one hit).
  Wall gone = wall;
  gone.faceX = 5.0;
  for (int i = 0; i < 3; ++i) insert(map, wallScan(origin, gone, 80.0, 50.0, 120, 60, 4.5));
  EXPECT_FALSE(checker->inCollision(pose));
  EXPECT_GT(field->distance(pose.position), 0.5);
  agree();
  expectViewsAgree(map, kRoom);
}

TEST(KnownMap, SameScansGiveTheSameMap) {
  const auto build = [] {
    auto map = std::make_unique<KnownMap>(kRoom, 0.1, 1.0, BodyShape{});
    std::mt19937_64 rng(21);
    std::vector<std::size_t> counts;
    for (int s = 0; s < 8; ++s) {
      const MapUpdateStats st = insert(*map, randomScan(rng, {0.5, 0.5, 0.5}, {5.5, 3.5, 1.5}, 600, 2.0));
      counts.insert(counts.end(),
                    {st.newlyOccupied, st.newlyFree, st.planningFlips, st.fieldVoxelsRecomputed});
    }
    return std::make_pair(std::move(map), counts);
  };
  const auto a = build(), b = build();
  EXPECT_EQ(a.second, b.second);
  EXPECT_EQ(treeBytes(*a.first->octree()), treeBytes(*b.first->octree()));
  EXPECT_EQ(treeBytes(*a.first->planningScene()->octree), treeBytes(*b.first->planningScene()->octree));
  EXPECT_EQ(fieldDifferences(*a.first->field(), *b.first->field()), 0u);
}

TEST(KnownMap, BadInputIsAnInputError) {
  EXPECT_THROW(KnownMap(kRoom, 0.0, 1.0, BodyShape{}), InputError);
  EXPECT_THROW(KnownMap(kRoom, 0.1, -1.0, BodyShape{}), InputError);
  EXPECT_THROW(KnownMap(box({0, 0, 0}, {0, 1, 1}), 0.1, 1.0, BodyShape{}), InputError);
  KnownMap map(kRoom, 0.1, 1.0, BodyShape{});
  const std::vector<Eigen::Vector3d> none;
  EXPECT_THROW(map.insertScan({1, 1, 1}, none, none, 0.0), InputError);
  EXPECT_THROW(map.insertScan({NAN, 1, 1}, none, none, 2.0), InputError);
  // Non-finite points are skipped, not inserted.
  const MapUpdateStats s = map.insertScan({1, 1, 1}, {{NAN, 0, 0}}, {{1, 1, 1}}, 2.0);
  EXPECT_FALSE(s.changed);
}

}  // namespace
}  // namespace morphplan::test
