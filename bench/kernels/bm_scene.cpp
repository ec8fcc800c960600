// Scene kernels: generating and rasterising the default narrow_gaps world, loading the real map.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include "core/scene.h"
#include "core/scene_generator.h"

namespace {

void BM_SceneGenerateNarrowGaps(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state) {
    morphplan::Scene s = morphplan::generateScene("narrow_gaps", seed);
    benchmark::DoNotOptimize(s.octree.get());
  }
}
BENCHMARK(BM_SceneGenerateNarrowGaps)->Unit(benchmark::kMillisecond);

void BM_SceneRasteriseNarrowGaps(benchmark::State& state) {
  const morphplan::Scene s = morphplan::generateScene("narrow_gaps", 1);
  for (auto _ : state) {
    auto tree = morphplan::rasterisePrimitives(s.primitives, s.bounds, s.resolution);
    benchmark::DoNotOptimize(tree.get());
  }
  state.counters["occupied_voxels"] = static_cast<double>(s.occupiedLeafCount());
}
BENCHMARK(BM_SceneRasteriseNarrowGaps)->Unit(benchmark::kMillisecond);

void BM_SceneGenerateGraspTransport(benchmark::State& state) {
  for (auto _ : state) {
    morphplan::Scene s = morphplan::generateScene("grasp_transport", 1);
    benchmark::DoNotOptimize(s.octree.get());
  }
}
BENCHMARK(BM_SceneGenerateGraspTransport)->Unit(benchmark::kMillisecond);

void BM_SceneLoadGeb079(benchmark::State& state) {
  const std::string path = std::string(MORPHPLAN_SOURCE_DIR) + "/configs/maps/geb079.bt";
  for (auto _ : state) {
    auto s = morphplan::loadScene(path);
    benchmark::DoNotOptimize(s.get());
  }
}
BENCHMARK(BM_SceneLoadGeb079)->Unit(benchmark::kMillisecond);

}  // namespace
