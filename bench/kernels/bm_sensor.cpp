// Range-sensor kernels: one scan of each shipped sensor (configs/sensors/) ray-cast through the
// true narrow_gaps world (40 x 10 x 4 m at 0.1 m, seed 1), and OctoMap's insertPointCloud of that
// scan (with max range) into a 0.1 m map that already holds the scans of the whole corridor (the
// steady state of a flight). The camera insert is also swept over ray grids, which is how the
// shipped grid was chosen (docs/BENCHMARKS.md, session 6).
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/truth_monitor.h"
#include "sim/range_sensor.h"

namespace {

using namespace morphplan;

const Scene& world() {
  static const Scene scene = generateScene("narrow_gaps", 1);
  return scene;
}

// Poses along the corridor's centre line at flight height, looking ahead, yawing a little.
std::vector<std::pair<Eigen::Vector3d, Eigen::Quaterniond>> corridorPoses() {
  const Scene& s = world();
  std::vector<std::pair<Eigen::Vector3d, Eigen::Quaterniond>> poses;
  for (int k = 0; k < 16; ++k) {
    const Eigen::Vector3d p(s.start->position.x() + 2.3 * k, s.start->position.y(), s.start->position.z());
    poses.emplace_back(p,
                       Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * ((k % 5) - 2), Eigen::Vector3d::UnitZ())));
  }
  return poses;
}

RangeSensorConfig shipped(const std::string& name) {
  return loadRangeSensorConfig(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/sensors/" + name + ".yaml");
}

RangeSensor sensorOf(const RangeSensorConfig& config) {
  return RangeSensor(config, world().octree, 1);
}

// The scan as OctoMap takes it: hits as they are, free ends one voxel beyond max range so that
// insertPointCloud's max range clears their rays without marking an endpoint.
octomap::Pointcloud cloudOf(const RangeScan& scan, double resolution) {
  octomap::Pointcloud cloud;
  cloud.reserve(scan.hits.size() + scan.freeEnds.size());
  for (const auto& h : scan.hits)
    cloud.push_back(static_cast<float>(h.x()), static_cast<float>(h.y()), static_cast<float>(h.z()));
  const double stretch = (scan.maxRangeM + resolution) / scan.maxRangeM;
  for (const auto& f : scan.freeEnds) {
    const Eigen::Vector3d e = scan.origin + stretch * (f - scan.origin);
    cloud.push_back(static_cast<float>(e.x()), static_cast<float>(e.y()), static_cast<float>(e.z()));
  }
  return cloud;
}

octomap::point3d point(const Eigen::Vector3d& p) {
  return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
}

void scanKernel(benchmark::State& state, const RangeSensorConfig& config) {
  const RangeSensor sensor = sensorOf(config);
  const auto poses = corridorPoses();
  std::size_t i = 0, hits = 0, scans = 0;
  for (auto _ : state) {
    const auto& [p, q] = poses[i++ % poses.size()];
    const RangeScan scan = sensor.scan(p, q, 0.01 * static_cast<double>(i));
    hits += scan.hits.size();
    ++scans;
    benchmark::DoNotOptimize(scan.hits.data());
  }
  state.counters["rays"] = static_cast<double>(sensor.rayDirections().size());
  state.counters["hits"] = static_cast<double>(hits) / static_cast<double>(scans);
}

// `warm`: into a map that already holds every scan of the corridor (most voxels seen before,
// many at OctoMap's clamping bounds, where updates stop early: a flight's steady state).
// Otherwise into an empty map each time (every voxel new: the cost of first sight).
// `lazy`: insertPointCloud's lazy_eval (inner nodes not updated; the map must call
// updateInnerOccupancy() before it is read).
void insertKernel(benchmark::State& state, const RangeSensorConfig& config, bool warm, bool lazy = false) {
  const RangeSensor sensor = sensorOf(config);
  const double res = world().resolution;
  std::vector<std::pair<octomap::Pointcloud, octomap::point3d>> scans;
  std::size_t points = 0;
  for (const auto& [p, q] : corridorPoses()) {
    const RangeScan scan = sensor.scan(p, q, 0.0);
    scans.emplace_back(cloudOf(scan, res), point(scan.origin));
    points += scans.back().first.size();
  }
  auto map = std::make_unique<octomap::OcTree>(res);
  if (warm)
    for (const auto& [cloud, origin] : scans) map->insertPointCloud(cloud, origin, config.maxRangeM);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [cloud, origin] = scans[i++ % scans.size()];
    if (!warm) {
      state.PauseTiming();
      map = std::make_unique<octomap::OcTree>(res);
      state.ResumeTiming();
    }
    map->insertPointCloud(cloud, origin, config.maxRangeM, lazy);
  }
  state.counters["rays"] = static_cast<double>(sensor.rayDirections().size());
  state.counters["returns"] = static_cast<double>(points) / static_cast<double>(scans.size());
  state.SetLabel(std::string(warm ? "warm map" : "empty map") + (lazy ? ", lazy" : ""));
}

void BM_DepthCameraScan(benchmark::State& state) {
  scanKernel(state, shipped("depth_camera"));
}
BENCHMARK(BM_DepthCameraScan)->Unit(benchmark::kMillisecond);

void BM_Lidar16Scan(benchmark::State& state) {
  scanKernel(state, shipped("lidar_16"));
}
BENCHMARK(BM_Lidar16Scan)->Unit(benchmark::kMillisecond);

// Arg 1: into the warm map, 0: into an empty one (see insertKernel).
void BM_DepthCameraInsert(benchmark::State& state) {
  insertKernel(state, shipped("depth_camera"), state.range(0) == 1);
}
BENCHMARK(BM_DepthCameraInsert)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Lidar16Insert(benchmark::State& state) {
  insertKernel(state, shipped("lidar_16"), state.range(0) == 1);
}
BENCHMARK(BM_Lidar16Insert)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Arg 0: shipped camera, 1: shipped lidar; into an empty map with lazy_eval (see insertKernel).
void BM_InsertLazy(benchmark::State& state) {
  insertKernel(state, shipped(state.range(0) == 0 ? "depth_camera" : "lidar_16"), false, true);
}
BENCHMARK(BM_InsertLazy)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The camera's insert cost against its ray grid (columns x rows), for choosing the grid.
void BM_DepthCameraInsertGrid(benchmark::State& state) {
  RangeSensorConfig config = shipped("depth_camera");
  config.columns = static_cast<int>(state.range(0));
  config.rows = static_cast<int>(state.range(1));
  insertKernel(state, config, false);
}
BENCHMARK(BM_DepthCameraInsertGrid)
    ->Args({16, 11})
    ->Args({20, 14})
    ->Args({24, 16})
    ->Args({32, 24})
    ->Args({48, 32})
    ->Unit(benchmark::kMillisecond);

// The lidar's insert cost against its columns per revolution (16 beams), for choosing them.
void BM_Lidar16InsertColumns(benchmark::State& state) {
  RangeSensorConfig config = shipped("lidar_16");
  config.columns = static_cast<int>(state.range(0));
  insertKernel(state, config, false);
}
BENCHMARK(BM_Lidar16InsertColumns)->Arg(24)->Arg(45)->Arg(90)->Unit(benchmark::kMillisecond);

// One truth check (exact FCL of the body plus the clearance on the true field) per simulation
// step: poses every 2 cm along the corridor's centre line, through the walls' gaps and into them.
void BM_TruthMonitorCheck(benchmark::State& state) {
  const auto truth = std::make_shared<const Scene>(world());
  const RobotModelPtr robot = RobotModel::loadDefault();
  TruthMonitor monitor(truth, robot, std::nullopt);
  const Eigen::Vector3d start = truth->start->position, goal = truth->goal->position;
  const int n = static_cast<int>((goal - start).norm() / 0.02);
  int i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d p = start + (goal - start) * (static_cast<double>(i++ % n) / n);
    benchmark::DoNotOptimize(monitor.check(0.0, p, Eigen::Quaterniond::Identity(), robot->maxRadius()));
  }
  state.counters["colliding"] =
      static_cast<double>(monitor.collidingPoses()) / static_cast<double>(monitor.checkedPoses());
}
BENCHMARK(BM_TruthMonitorCheck)->Unit(benchmark::kMicrosecond);

}  // namespace
