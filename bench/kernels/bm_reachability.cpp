// Reachability pre-check kernels (collision/reachability.h): a reachable query on the scanned map
// geb079 and on the narrow_gaps world at r_min and r_max, and enclosed goals (a sealed room in
// an empty hall, and one built into geb079's corridor). Arg: radius in mm.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <memory>
#include <string>

#include "collision/reachability.h"
#include "core/scene_generator.h"

namespace {

using namespace morphplan;

constexpr double kHeight = 0.10;

struct Query {
  Scene scene;
  DistanceFieldPtr field;
  Eigen::Vector3d start, goal;
};

/** A hollow box (walls one voxel thick, inner half-size h) around c, occupied voxel by voxel. */
void addSealedRoom(octomap::OcTree& tree, const Eigen::Vector3d& c, double h) {
  const double res = tree.getResolution();
  const int n = static_cast<int>(h / res) + 1;
  // On voxel centres: points on voxel faces could round into the same voxel and leave holes.
  const Eigen::Vector3d centre = ((c / res).array().floor() + 0.5) * res;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k)
        if (std::abs(i) == n || std::abs(j) == n || std::abs(k) == n)
          // A large log-odds step: one hit would not turn a scanned free voxel occupied.
          tree.updateNode(octomap::point3d(centre.x() + i * res, centre.y() + j * res, centre.z() + k * res),
                          10.0f);
}

Query geb079(bool sealedGoal) {
  Query q;
  q.scene = *loadScene(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/maps/geb079.bt");
  q.start = Eigen::Vector3d(-6.0, 0.0, 1.0);
  q.goal = Eigen::Vector3d(8.0, 0.0, 1.0);
  if (sealedGoal) {
    auto tree = std::make_shared<octomap::OcTree>(*q.scene.octree);
    addSealedRoom(*tree, q.goal, 0.6);
    q.scene.octree = tree;
  }
  q.field = DistanceField::fromScene(q.scene);
  return q;
}

Query narrowGaps() {
  Query q;
  q.scene = generateScene("narrow_gaps", 1);
  q.field = DistanceField::fromScene(q.scene);
  q.start = q.scene.start->position;
  q.goal = q.scene.goal->position;
  return q;
}

Query sealedHall() {
  Query q;
  q.scene.bounds.min = Eigen::Vector3d(0, -3, 0);
  q.scene.bounds.max = Eigen::Vector3d(6, 3, 2);
  q.scene.resolution = 0.05;
  auto tree = std::make_shared<octomap::OcTree>(0.05);
  tree->updateNode(octomap::point3d(0.025f, -2.975f, 0.025f), true);
  addSealedRoom(*tree, Eigen::Vector3d(5.025, 0.025, 1.025), 0.6);
  q.scene.octree = tree;
  q.field = DistanceField::fromScene(q.scene);
  q.start = Eigen::Vector3d(1.0, 0.0, 1.0);
  q.goal = Eigen::Vector3d(5.025, 0.025, 1.025);
  return q;
}

void run(benchmark::State& state, const Query& q) {
  const double r = state.range(0) * 1e-3;
  ReachabilityOptions o;
  o.horizontalRadiusM = r;
  ReachabilityResult res;
  for (auto _ : state) {
    res =
        checkReachability(*q.field, q.scene.bounds, q.start, q.goal, cylinderCentreClearance(r, kHeight), o);
    benchmark::DoNotOptimize(res.visitedCells);
  }
  state.counters["visited"] = static_cast<double>(res.visitedCells);
  state.counters["reachable"] = res.reachable() ? 1.0 : 0.0;
}

void BM_Reachability_Geb079Corridor(benchmark::State& state) {
  static const Query q = geb079(false);
  run(state, q);
}
BENCHMARK(BM_Reachability_Geb079Corridor)->Arg(130)->Arg(210)->Unit(benchmark::kMillisecond);

void BM_Reachability_Geb079SealedGoal(benchmark::State& state) {
  static const Query q = geb079(true);
  run(state, q);
}
BENCHMARK(BM_Reachability_Geb079SealedGoal)->Arg(130)->Arg(210)->Unit(benchmark::kMillisecond);

void BM_Reachability_NarrowGaps(benchmark::State& state) {
  static const Query q = narrowGaps();
  run(state, q);
}
BENCHMARK(BM_Reachability_NarrowGaps)->Arg(130)->Arg(210)->Unit(benchmark::kMillisecond);

void BM_Reachability_SealedRoom(benchmark::State& state) {
  static const Query q = sealedHall();
  run(state, q);
}
BENCHMARK(BM_Reachability_SealedRoom)->Arg(130)->Arg(210)->Unit(benchmark::kMillisecond);

}  // namespace
