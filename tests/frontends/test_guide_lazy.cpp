// The lazy guide (resumable reverse A* over blocks opened on first touch) against a full
// Dijkstra over every block, written here independently (binary heap, cell adjacency by brute
// force): the same labels bit for bit wherever it is asked, in any order, and the same descent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>

#include "collision/distance_field.h"
#include "frontend_test_support.h"
#include "plugins/frontends/guide_distance_field.h"
#include "plugins/frontends/kinodynamic_astar.h"

namespace morphplan::test {
namespace {

constexpr double kRMin = 0.131, kRMax = 0.211, kMargin = 0.05, kCellRes = 0.2;

// Labels of every block by a plain Dijkstra from the goal's block over the masks and factors the
// guide reports (openness itself is tested in test_guide_distance_field.cpp). Float labels with
// the guide's step arithmetic, so the fixed point is the same one.
struct ReferenceGuide {
  Eigen::Vector3i dims;
  std::vector<float> dist;
  std::vector<unsigned char> mask;
  std::vector<float> factor;

  int index(const Eigen::Vector3i& c) const { return (c.x() * dims.y() + c.y()) * dims.z() + c.z(); }
  bool inside(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && (c.array() < dims.array()).all();
  }
  // Two blocks are joined when an open cell of one is 26-adjacent to an open cell of the other.
  bool joined(const Eigen::Vector3i& a, const Eigen::Vector3i& b) const {
    const unsigned char ma = mask[static_cast<std::size_t>(index(a))],
                        mb = mask[static_cast<std::size_t>(index(b))];
    for (int la = 0; la < 8; ++la)
      for (int lb = 0; lb < 8; ++lb) {
        if (!(ma >> la & 1) || !(mb >> lb & 1)) continue;
        const Eigen::Vector3i ca = 2 * a + Eigen::Vector3i(la >> 2, (la >> 1) & 1, la & 1);
        const Eigen::Vector3i cb = 2 * b + Eigen::Vector3i(lb >> 2, (lb >> 1) & 1, lb & 1);
        if ((ca - cb).cwiseAbs().maxCoeff() <= 1) return true;
      }
    return false;
  }

  ReferenceGuide(const GuideDistanceField& masks, const Eigen::Vector3i& goal, double blockRes) {
    dims = masks.dimensions();
    const std::size_t n = static_cast<std::size_t>(dims.prod());
    dist.assign(n, std::numeric_limits<float>::infinity());
    mask.resize(n);
    factor.resize(n);
    for (int x = 0; x < dims.x(); ++x)
      for (int y = 0; y < dims.y(); ++y)
        for (int z = 0; z < dims.z(); ++z) {
          const std::size_t i = static_cast<std::size_t>(index({x, y, z}));
          mask[i] = masks.cellMask(x, y, z);
          factor[i] = static_cast<float>(masks.stepFactor(x, y, z));
        }
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    dist[static_cast<std::size_t>(index(goal))] = 0.0f;
    q.push({0.0f, index(goal)});
    while (!q.empty()) {
      const auto [d, i] = q.top();
      q.pop();
      if (d != dist[static_cast<std::size_t>(i)]) continue;
      const Eigen::Vector3i c(i / (dims.y() * dims.z()), (i / dims.z()) % dims.y(), i % dims.z());
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const Eigen::Vector3i o(dx, dy, dz), m = c + o;
            if (o.isZero() || !inside(m) || !joined(c, m)) continue;
            const std::size_t j = static_cast<std::size_t>(index(m));
            const float step = static_cast<float>(blockRes * std::sqrt(static_cast<double>(o.squaredNorm())));
            const float nd = d + step * factor[j];
            if (nd < dist[j]) {
              dist[j] = nd;
              q.push({nd, static_cast<int>(j)});
            }
          }
    }
  }
  float at(const Eigen::Vector3i& c) const { return dist[static_cast<std::size_t>(index(c))]; }
};

// A random scene: boxes and thin slabs in a 8 x 6 x 2.5 m box at 0.1 m.
ScenePtr randomScene(std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(0.0, 8.0), uy(-3.0, 3.0), uz(0.0, 2.5), us(0.1, 1.5);
  std::vector<Primitive> prims;
  const int n = 8 + static_cast<int>(rng() % 12);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d size(us(rng), us(rng), us(rng));
    if (i % 3 == 0) size[static_cast<int>(rng() % 3)] = 0.1;  // a thin wall
    prims.push_back(box({ux(rng), uy(rng), uz(rng)}, size));
  }
  Bounds b;
  b.min = Eigen::Vector3d(0.0, -3.0, 0.0);
  b.max = Eigen::Vector3d(8.0, 3.0, 2.5);
  return sceneFromPrimitives("random", prims, b, 0.1);
}

Eigen::Vector3d freePoint(std::mt19937& rng, const DistanceField& field, const Bounds& b) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p = b.min + (b.max - b.min).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    if (field.distance(p) > kRMin + kMargin) return p;
  }
  return 0.5 * (b.min + b.max);
}

Eigen::Vector3i blockOf(const Eigen::Vector3d& p, const Bounds& b) {
  return ((p - b.min) / (2.0 * kCellRes)).array().floor().cast<int>();
}

GuideCostModel costsFor(int variant) {
  return variant % 2 ? GuideCostModel{2.0, kRMin, kRMax, kRMax, kMargin} : GuideCostModel{};
}

TEST(GuideLazy, LabelsEqualAFullDijkstraOnRandomScenesInAnyQueryOrder) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 8; ++trial) {
    const ScenePtr scene = randomScene(rng);
    const DistanceFieldPtr field = DistanceField::fromScene(*scene);
    const Bounds& b = scene->bounds;
    const Eigen::Vector3d goal = freePoint(rng, *field, b), start = freePoint(rng, *field, b);
    const GuideCostModel costs = costsFor(trial);
    GuideDistanceField masks, lazy;
    // Both strategies (Auto picks one by the corridor's share of the grid).
    lazy.setStrategy(trial % 4 < 2 ? GuideStrategy::Lazy : GuideStrategy::Eager);
    masks.build(*field, b, goal, kCellRes, kRMin + kMargin, 0.05, costs);  // no start: settles nothing
    const ReferenceGuide ref(masks, blockOf(goal, b), 2.0 * kCellRes);
    lazy.build(*field, b, goal, kCellRes, kRMin + kMargin, 0.05, costs, start);
    const Eigen::Vector3i dims = lazy.dimensions();
    ASSERT_EQ(dims, ref.dims);
    const std::size_t total = static_cast<std::size_t>(dims.prod());
    EXPECT_LE(lazy.settledBlocks(), total);
    if (trial % 4 >= 2) {
      EXPECT_EQ(lazy.openedBlocks(), total);
    }
    // The A*'s own questions first: the start, then points around the route.
    const double diag = std::sqrt(3.0) * 2.0 * kCellRes;
    const float refStart = ref.at(blockOf(start, b));
    EXPECT_EQ(lazy.distance(start), std::isfinite(refStart) ? std::max(0.0, refStart - diag) : -1.0) << trial;
    std::uniform_real_distribution<double> t(0.0, 1.0), off(-1.0, 1.0);
    for (int k = 0; k < 200; ++k) {
      Eigen::Vector3d p = start + t(rng) * (goal - start) + Eigen::Vector3d(off(rng), off(rng), off(rng));
      p = p.cwiseMax(b.min).cwiseMin(b.max - Eigen::Vector3d::Constant(1e-6));
      const float r = ref.at(blockOf(p, b));
      ASSERT_EQ(lazy.distance(p), std::isfinite(r) ? std::max(0.0, r - diag) : -1.0) << trial << " " << k;
    }
    // The same descent path (it settles neighbours only as far as it needs).
    const std::vector<Eigen::Vector3d> descent = lazy.descentPath(start);
    if (std::isfinite(refStart)) {
      ASSERT_FALSE(descent.empty());
      Eigen::Vector3i c = blockOf(start, b);
      for (std::size_t i = 1; i < descent.size(); ++i) {
        // Each step goes to the first strictly lowest-labelled neighbour in offset order.
        Eigen::Vector3i best = c;
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              const Eigen::Vector3i m = c + Eigen::Vector3i(dx, dy, dz);
              if (ref.inside(m) && ref.at(m) < ref.at(best)) best = m;
            }
        ASSERT_EQ(blockOf(descent[i], b), best) << trial << " step " << i;
        c = best;
      }
      EXPECT_EQ(ref.at(c), 0.0f);
    } else {
      EXPECT_TRUE(descent.empty());
    }
    // Then every block, in a random order (unreachable pockets exhaust the search).
    std::vector<int> order(total);
    for (std::size_t i = 0; i < total; ++i) order[i] = static_cast<int>(i);
    std::shuffle(order.begin(), order.end(), rng);
    for (const int i : order) {
      const Eigen::Vector3i c(i / (dims.y() * dims.z()), (i / dims.z()) % dims.y(), i % dims.z());
      ASSERT_EQ(lazy.cellDistance(c.x(), c.y(), c.z()), static_cast<double>(ref.at(c))) << trial;
    }
  }
}

// Without a start the guide is a plain resumable Dijkstra: the same labels.
TEST(GuideLazy, UnaimedGuideGivesTheSameLabels) {
  std::mt19937 rng(11);
  const ScenePtr scene = randomScene(rng);
  const DistanceFieldPtr field = DistanceField::fromScene(*scene);
  const Bounds& b = scene->bounds;
  const Eigen::Vector3d goal = freePoint(rng, *field, b);
  GuideDistanceField guide;
  guide.setStrategy(GuideStrategy::Lazy);
  guide.build(*field, b, goal, kCellRes, kRMin + kMargin, 0.05, costsFor(1));
  EXPECT_EQ(guide.settledBlocks(), 0u);
  const ReferenceGuide ref(guide, blockOf(goal, b), 2.0 * kCellRes);
  const Eigen::Vector3i dims = guide.dimensions();
  for (int x = dims.x() - 1; x >= 0; --x)
    for (int y = 0; y < dims.y(); ++y)
      for (int z = 0; z < dims.z(); ++z) ASSERT_EQ(guide.cellDistance(x, y, z), ref.at({x, y, z}));
}

// On a long open corridor a query between two nearby points settles a small part of the grid
// and holds a small part of its memory: the work follows the corridor, not the bounds.
TEST(GuideLazy, WorkAndMemoryFollowTheCorridor) {
  Bounds b;
  b.min = Eigen::Vector3d(0.0, -3.0, 0.0);
  b.max = Eigen::Vector3d(160.0, 3.0, 3.0);
  const ScenePtr scene = sceneFromPrimitives("corridor", {box({80.0, 0.0, 1.5}, {0.2, 2.0, 1.0})}, b, 0.1);
  const DistanceFieldPtr field = DistanceField::fromScene(*scene);
  const Eigen::Vector3d start(76.0, 0.0, 1.5), goal(84.0, 0.0, 1.5);
  GuideDistanceField guide;
  guide.build(*field, b, goal, kCellRes, kRMin + kMargin, 0.05, costsFor(1), start);
  const std::size_t total = static_cast<std::size_t>(guide.dimensions().prod());
  ASSERT_GE(guide.distance(start), 0.0);
  EXPECT_GT(guide.distance(start), (goal - start).norm() - 1.0);  // round the obstacle
  EXPECT_LT(guide.settledBlocks(), total / 10) << total;
  EXPECT_LT(guide.openedBlocks(), total / 5) << total;
  // Eager storage was 13 bytes per block (label, clearance, factor, mask).
  EXPECT_LT(guide.memoryBytes(), total * 13 / 4);
  // The descent path to the goal and back keeps to the corridor's middle part too.
  const std::vector<Eigen::Vector3d> path = guide.descentPath(start);
  ASSERT_GE(path.size(), 10u);
  for (const Eigen::Vector3d& p : path) EXPECT_TRUE(p.x() > 74.0 && p.x() < 86.0) << p.transpose();
  EXPECT_LT(guide.settledBlocks(), total / 10);
}

// Same query, same answers and the same plan twice (the lazy state does not leak between runs).
TEST(GuideLazy, SameQuerySamePlan) {
  const ScenePtr scene = wallScene();
  const PlanningProblem pb = makeProblem(scene, {1.5, 0.0, 1.0}, {4.5, 0.0, 1.0}, RadiusMode::Adaptive, 20.0);
  KinodynamicAStarConfig cfg;
  cfg.guideAfterExpansions = 0;  // the guide from the start
  KinodynamicAStar astar(cfg);
  const FrontEndResult a = astar.plan(pb), b = astar.plan(pb);
  ASSERT_EQ(a.status, PlanStatus::Success) << a.message;
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    EXPECT_EQ(a.waypoints[i].p, b.waypoints[i].p);
    EXPECT_EQ(a.waypoints[i].r, b.waypoints[i].r);
    EXPECT_EQ(a.waypoints[i].t, b.waypoints[i].t);
  }
  EXPECT_EQ(a.stats.expandedNodes, b.stats.expandedNodes);
}

}  // namespace
}  // namespace morphplan::test
