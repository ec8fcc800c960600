// Known map kernels: insertScan of a depth-camera scan (1k to 5k rays, 87 x 58 deg, 6 m) into
// a 20 x 6 x 3 m map at 0.1 m (field saturating at 2 m), as the sensor flies down the map at
// 0.1 m per scan (1.5 m/s at 15 Hz); counters split the update into octree, field and FCL.
// The scene is analytic (floor, three walls with a gap, pillars), ray-cast here.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "collision/known_map.h"

namespace {

using namespace morphplan;

struct Box {
  Eigen::Vector3d lo, hi;
};

std::vector<Box> sceneBoxes() {
  std::vector<Box> b;
  b.push_back({{-1.0, -1.0, -0.2}, {21.0, 7.0, 0.0}});  // floor
  for (const double x : {5.0, 10.0, 15.0}) {            // walls with a 1 x 1 m gap at y 2.5-3.5
    b.push_back({{x, 0.0, 0.0}, {x + 0.2, 2.5, 3.0}});
    b.push_back({{x, 3.5, 0.0}, {x + 0.2, 6.0, 3.0}});
    b.push_back({{x, 2.5, 0.0}, {x + 0.2, 3.5, 1.0}});
    b.push_back({{x, 2.5, 2.0}, {x + 0.2, 3.5, 3.0}});
  }
  for (const double x : {2.5, 7.5, 12.5, 17.5}) b.push_back({{x, 1.0, 0.0}, {x + 0.4, 1.4, 3.0}});  // pillars
  return b;
}

// Nearest entry of the ray o + t d into any box (slab test), or infinity.
double castRay(const std::vector<Box>& boxes, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes) {
    double t0 = 0.0, t1 = best;
    for (int a = 0; a < 3 && t0 <= t1; ++a) {
      const double inv = 1.0 / d[a];
      double ta = (b.lo[a] - o[a]) * inv, tb = (b.hi[a] - o[a]) * inv;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 <= t1) best = t0;
  }
  return best;
}

struct Scan {
  Eigen::Vector3d origin;
  std::vector<Eigen::Vector3d> hits, freeEnds;
};

// The camera at (x, 3, 1.5) looking along +x; rays on a columns x rows grid (1.5 : 1).
Scan cameraScan(const std::vector<Box>& boxes, double x, int rays) {
  const int rows = std::max(2, static_cast<int>(std::lround(std::sqrt(rays / 1.5))));
  const int columns = std::max(2, rays / rows);
  constexpr double kRange = 6.0, kDeg = M_PI / 180.0;
  Scan s;
  s.origin = {x, 3.0 + 0.3 * std::sin(x), 1.5};
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < rows; ++r) {
      const double yaw = (-0.5 + (c + 0.5) / columns) * 87.0 * kDeg + 0.1 * std::sin(0.7 * x);
      const double pitch = (-0.5 + (r + 0.5) / rows) * 58.0 * kDeg;
      const Eigen::Vector3d d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                              std::sin(pitch));
      const double t = castRay(boxes, s.origin, d);
      if (t <= kRange)
        s.hits.push_back(s.origin + (t + 0.02) * d);
      else
        s.freeEnds.push_back(s.origin + kRange * d);
    }
  return s;
}

struct Flight {
  std::vector<Scan> scans;  // from x = 0.5 to 15.5 at 0.1 m
};

const Flight& flight(int rays) {
  static std::map<int, std::unique_ptr<Flight>> cache;
  auto& f = cache[rays];
  if (!f) {
    f = std::make_unique<Flight>();
    const std::vector<Box> boxes = sceneBoxes();
    for (int i = 0; i < 150; ++i) f->scans.push_back(cameraScan(boxes, 0.5 + 0.1 * i, rays));
  }
  return *f;
}

std::unique_ptr<KnownMap> freshMap(double fieldMaxDistanceM = 2.0) {
  Bounds b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {20.0, 6.0, 3.0};
  return std::make_unique<KnownMap>(b, 0.1, fieldMaxDistanceM, BodyShape{});
}

// One iteration inserts the next scan of the flight; the map starts afresh (untimed) after the
// last one, so every figure averages over the whole flight, the first scans included.
// Arguments: rays per scan, field saturation distance in cm.
void BM_KnownMapInsertScan(benchmark::State& state) {
  const Flight& f = flight(static_cast<int>(state.range(0)));
  const double maxDistance = 0.01 * static_cast<double>(state.range(1));
  std::unique_ptr<KnownMap> map = freshMap(maxDistance);
  std::size_t next = 0;
  double octree = 0.0, field = 0.0, fcl = 0.0, total = 0.0, worst = 0.0, steady = 0.0;
  std::size_t flips = 0, steadyScans = 0;
  for (auto _ : state) {
    if (next == f.scans.size()) {
      state.PauseTiming();
      map = freshMap(maxDistance);
      next = 0;
      state.ResumeTiming();
    }
    const bool warm = next >= 20;  // past the first 2 m of the flight
    const Scan& s = f.scans[next++];
    const MapUpdateStats st = map->insertScan(s.origin, s.hits, s.freeEnds, 6.0);
    if (warm) {
      steady += st.totalS;
      ++steadyScans;
    }
    octree += st.octreeS;
    field += st.fieldS;
    fcl += st.fclS;
    total += st.totalS;
    worst = std::max(worst, st.totalS);
    flips += st.planningFlips;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["octree_ms"] = 1e3 * octree / n;
  state.counters["field_ms"] = 1e3 * field / n;
  state.counters["fcl_ms"] = 1e3 * fcl / n;
  state.counters["total_ms"] = 1e3 * total / n;
  state.counters["worst_ms"] = 1e3 * worst;
  state.counters["steady_ms"] = steadyScans ? 1e3 * steady / static_cast<double>(steadyScans) : 0.0;
  state.counters["flips"] = static_cast<double>(flips) / n;
  state.counters["known"] = map->knownFraction();
}
BENCHMARK(BM_KnownMapInsertScan)
    ->Args({1000, 200})
    ->Args({2000, 200})
    ->Args({5000, 200})
    ->Args({2000, 100})
    ->Args({4240, 200})  // the shipped camera's 80 x 53 rays
    ->Args({4240, 100})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(150);

// The baseline the incremental update replaces: a full field rebuild of the same map.
void BM_KnownMapFullFieldRebuild(benchmark::State& state) {
  const Flight& f = flight(2000);
  std::unique_ptr<KnownMap> map = freshMap();
  for (std::size_t i = 0; i < 30; ++i)
    map->insertScan(f.scans[i].origin, f.scans[i].hits, f.scans[i].freeEnds, 6.0);
  const ScenePtr scene = map->planningScene();
  for (auto _ : state) {
    DistanceField full(*scene->octree, scene->bounds, scene->resolution, 2.0);
    benchmark::DoNotOptimize(full.voxelDistance(10, 10, 10));
  }
}
BENCHMARK(BM_KnownMapFullFieldRebuild)->Unit(benchmark::kMillisecond)->Iterations(10);

// Construction (no prior): the pessimistic tree and the field over the whole unknown map.
void BM_KnownMapConstruct(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(freshMap());
}
BENCHMARK(BM_KnownMapConstruct)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
