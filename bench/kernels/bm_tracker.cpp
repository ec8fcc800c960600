// Moving-obstacle sensing kernels (issue 17): one scan of the shipped depth camera through the
// true narrow_gaps world with N analytic moving obstacles in view (N = 0 is the static scan, the
// paired baseline), and one obstacle-tracker update (+ one prediction) on such a scan with 10
// obstacles tracked (the steady state of a flight). Figures in docs/BENCHMARKS.md (session 6).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/scene_generator.h"
#include "pipeline/obstacle_tracker.h"
#include "sim/moving_obstacle_rays.h"
#include "sim/range_sensor.h"

namespace {

using namespace morphplan;

const Scene& trackerWorld() {
  static const Scene scene = generateScene("narrow_gaps", 1);
  return scene;
}

// N obstacles (spheres, cylinders and boxes in turn) crossing 1.5-5 m ahead of the start at up
// to 1.5 m/s.
std::vector<DynamicObstacle> crossers(int n) {
  const Eigen::Vector3d ahead = trackerWorld().start->position;
  std::vector<DynamicObstacle> out;
  for (int i = 0; i < n; ++i) {
    DynamicObstacle o;
    o.shape = static_cast<DynamicObstacle::Shape>(i % 3);
    o.radius = 0.3;
    o.height = 1.0;
    o.size = Eigen::Vector3d(0.4, 0.4, 1.0);
    o.motion.start = ahead + Eigen::Vector3d(1.5 + 0.35 * i, -1.5 + 0.3 * i, 0.1 * (i % 3));
    o.motion.velocity = Eigen::Vector3d(0.0, (i % 2 == 0 ? 1.0 : -1.0) * (0.5 + 0.1 * i), 0.0);
    out.push_back(o);
  }
  return out;
}

RangeSensor cameraWith(const std::vector<DynamicObstacle>& obstacles) {
  RangeSensor sensor(
      loadRangeSensorConfig(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/sensors/depth_camera.yaml"),
      trackerWorld().octree, 1);
  if (!obstacles.empty())
    sensor.addLabelledIntersector(
        MovingObstacleRays::intersector(std::make_shared<const MovingObstacleRays>(obstacles)));
  return sensor;
}

// Arg: the number of moving obstacles.
void BM_MovingObstacleScan(benchmark::State& state) {
  const RangeSensor sensor = cameraWith(crossers(static_cast<int>(state.range(0))));
  const Eigen::Vector3d p = trackerWorld().start->position;
  std::size_t i = 0, moving = 0;
  for (auto _ : state) {
    const double t = 0.5 * static_cast<double>(i++ % 8) / 8.0;
    const RangeScan scan = sensor.scan(p, Eigen::Quaterniond::Identity(), t);
    moving += scan.movingHits.size();
    benchmark::DoNotOptimize(scan.hits.data());
  }
  state.counters["moving_returns"] = static_cast<double>(moving) / static_cast<double>(i);
}
BENCHMARK(BM_MovingObstacleScan)->Arg(0)->Arg(10)->Unit(benchmark::kMicrosecond);

// One tracker update on a 10-obstacle scan and one 2 s prediction, tracks already established
// (the tracker is copied from a warmed one outside the timing).
void BM_TrackerUpdate(benchmark::State& state) {
  const std::vector<DynamicObstacle> obstacles = crossers(10);
  const RangeSensor sensor = cameraWith(obstacles);
  const Eigen::Vector3d p = trackerWorld().start->position;
  ObstacleTrackerConfig config;
  config.shapes = obstacles;
  ObstacleTracker warmed(config);
  const double dt = sensor.periodS();
  for (int k = 0; k < 15; ++k) warmed.update(sensor.scan(p, Eigen::Quaterniond::Identity(), k * dt), k * dt);
  const RangeScan next = sensor.scan(p, Eigen::Quaterniond::Identity(), 15 * dt);
  std::size_t tracks = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ObstacleTracker tracker = warmed;
    state.ResumeTiming();
    tracker.update(next, 15 * dt);
    benchmark::DoNotOptimize(tracker.predict(15 * dt, 2.0));
    tracks = tracker.tracks().size();
  }
  state.counters["tracks"] = static_cast<double>(tracks);
  state.counters["moving_returns"] = static_cast<double>(next.movingHits.size());
}
BENCHMARK(BM_TrackerUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace
