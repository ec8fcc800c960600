// Collision kernels: field query, 48-point clearance, FCL body-vs-octree, field build.
// Scene: the generated narrow_gaps benchmark world (40 x 10 x 4 m at 0.1 m, seed 1).
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "collision/fcl_checker.h"
#include "collision/shape_clearance.h"
#include "core/scene_generator.h"

namespace {

using namespace morphplan;

struct Fixture {
  Scene scene;
  DistanceFieldPtr field;
  std::vector<Eigen::Vector3d> anywhere;  // uniform in the bounds
  std::vector<BodyPose> near;             // body origin within 0.3 m + bounding radius of a surface
  std::vector<BodyPose> freeNear;         // of those, free by FCL
  std::vector<BodyPose> contact;          // of those, in collision by FCL
  std::vector<BodyPose> open;             // far from everything (> 1 m)
};

const Fixture& fixture() {
  static const std::unique_ptr<Fixture> f = [] {
    auto fx = std::make_unique<Fixture>();
    fx->scene = generateScene("narrow_gaps", 1);
    fx->field = DistanceField::fromScene(fx->scene);
    const FclCollisionChecker checker(fx->scene, BodyShape{});
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0), ur(0.131, 0.211), ut(-0.26, 0.26),
        uy(-3.14159, 3.14159);
    const Bounds& b = fx->scene.bounds;
    const Eigen::Vector3d lo = b.min.array() + 0.25, hi = b.max.array() - 0.25;
    while (fx->near.size() < 4096 || fx->open.size() < 1024) {
      const Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
      if (fx->anywhere.size() < 4096) fx->anywhere.push_back(p);
      BodyPose pose;
      pose.position = p;
      pose.radius = ur(rng);
      pose.rotation = (Eigen::AngleAxisd(uy(rng), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(ut(rng), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(ut(rng), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
      const double d = fx->field->distance(p);
      if (d < 0.52 && fx->near.size() < 4096) {
        fx->near.push_back(pose);
        (checker.inCollision(pose) ? fx->contact : fx->freeNear).push_back(pose);
      } else if (d > 1.0 && fx->open.size() < 1024) {
        fx->open.push_back(pose);
      }
    }
    return fx;
  }();
  return *f;
}

void BM_FieldQueryGradient(benchmark::State& state) {
  const Fixture& f = fixture();
  Eigen::Vector3d g;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.field->distance(f.anywhere[i++ & 4095], g));
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_FieldQueryGradient);

void BM_FieldQuery(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.field->distance(f.anywhere[i++ & 4095]));
}
BENCHMARK(BM_FieldQuery);

// 48 points (N_theta 16, N_l 2), gradients in p, r, R; near obstacles, early exit off.
void BM_Clearance48Near(benchmark::State& state) {
  const Fixture& f = fixture();
  ShapeClearance c(f.field, BodyShape{});
  c.setSkipMargin(std::numeric_limits<double>::infinity());
  std::size_t i = 0;
  for (auto _ : state) {
    const BodyPose& p = f.near[i++ & 4095];
    benchmark::DoNotOptimize(c.evaluate(p.position, p.radius, p.rotation));
  }
}
BENCHMARK(BM_Clearance48Near);

// Same in open space with the default early exit (one field read).
void BM_Clearance48OpenEarlyExit(benchmark::State& state) {
  const Fixture& f = fixture();
  const ShapeClearance c(f.field, BodyShape{});
  std::size_t i = 0;
  for (auto _ : state) {
    const BodyPose& p = f.open[i++ & 1023];
    benchmark::DoNotOptimize(c.evaluate(p.position, p.radius, p.rotation));
  }
}
BENCHMARK(BM_Clearance48OpenEarlyExit);

// With the default payload box (48 + 162 points).
void BM_ClearancePayloadNear(benchmark::State& state) {
  const Fixture& f = fixture();
  BodyShape shape;
  shape.payload = Payload{};
  ShapeClearance c(f.field, shape);
  c.setSkipMargin(std::numeric_limits<double>::infinity());
  std::size_t i = 0;
  for (auto _ : state) {
    const BodyPose& p = f.near[i++ & 4095];
    benchmark::DoNotOptimize(c.evaluate(p.position, p.radius, p.rotation));
  }
  state.counters["points"] = static_cast<double>(c.samples().size());
}
BENCHMARK(BM_ClearancePayloadNear);

void fclOver(benchmark::State& state, const std::vector<BodyPose>& poses) {
  const Fixture& f = fixture();
  const FclCollisionChecker checker(f.scene, BodyShape{});
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.inCollision(poses[i++ % poses.size()]));
  state.counters["poses"] = static_cast<double>(poses.size());
}
void BM_FclFreeNear(benchmark::State& state) {
  fclOver(state, fixture().freeNear);
}
void BM_FclContact(benchmark::State& state) {
  fclOver(state, fixture().contact);
}
void BM_FclOpen(benchmark::State& state) {
  fclOver(state, fixture().open);
}
BENCHMARK(BM_FclFreeNear);
BENCHMARK(BM_FclContact);
BENCHMARK(BM_FclOpen);

// Building the field for the 40 x 10 x 4 m scene at 0.1 m (1.7 M voxels with the padding).
void BM_FieldBuild(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto method = state.range(0) == 1 ? EdtMethod::DynamicEdt3d : EdtMethod::Separable;
  for (auto _ : state) {
    DistanceField field(*f.scene.octree, f.scene.bounds, 0.1, 2.0, method);
    benchmark::DoNotOptimize(field.occupiedVoxelCount());
  }
  state.SetLabel(method == EdtMethod::Separable ? "separable" : "dynamicEDT3D");
}
BENCHMARK(BM_FieldBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same field tile by tile (every tile queried once): the cost of the lazy path when a
// planner ends up needing all of it (halo overhead), against BM_FieldBuild/0.
void BM_FieldBuildLazyAllTiles(benchmark::State& state) {
  const Fixture& f = fixture();
  DistanceFieldOptions options;
  options.eagerVoxels = 0;
  for (auto _ : state) {
    DistanceField field(*f.scene.octree, f.scene.bounds, 0.1, options);
    const Eigen::Vector3i& n = field.dimensions();
    for (int x = 0; x < n.x(); x += 32)
      for (int y = 0; y < n.y(); y += 32)
        for (int z = 0; z < n.z(); z += 32) benchmark::DoNotOptimize(field.voxelDistance(x, y, z));
    benchmark::DoNotOptimize(field.tilesReady());
  }
}
BENCHMARK(BM_FieldBuildLazyAllTiles)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

namespace {

// The shipped real map, geb079 (39 x 15 x 3.1 m at 0.08 m: 3.9 M voxels with the padding).
void BM_FieldBuildGeb079(benchmark::State& state) {
  static const auto tree =
      std::make_shared<octomap::OcTree>(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/maps/geb079.bt");
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  morphplan::Bounds bounds;
  bounds.min = Eigen::Vector3d(x0, y0, z0);
  bounds.max = Eigen::Vector3d(x1, y1, z1);
  const auto method =
      state.range(0) == 0 ? morphplan::EdtMethod::Separable : morphplan::EdtMethod::DynamicEdt3d;
  for (auto _ : state) {
    morphplan::DistanceField field(*tree, bounds, tree->getResolution(), 2.0, method);
    benchmark::DoNotOptimize(field.occupiedVoxelCount());
    state.counters["MiB"] = static_cast<double>(field.allocatedBytes()) / 1048576.0;
  }
  state.SetLabel(method == morphplan::EdtMethod::Separable ? "separable" : "dynamicEDT3D");
}
BENCHMARK(BM_FieldBuildGeb079)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

// The FCL octree (collision object) of the demo scene, built once per plan next to the field.
void BM_FclTreeBuildGeb079(benchmark::State& state) {
  static const morphplan::ScenePtr scene =
      morphplan::loadScene(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/scenes/geb079_demo.yaml");
  for (auto _ : state) {
    const morphplan::FclCollisionChecker checker(*scene, morphplan::BodyShape{});
    benchmark::DoNotOptimize(&checker);
  }
}
BENCHMARK(BM_FclTreeBuildGeb079)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

namespace {

// The 2 km narrow_gaps scene (89 M voxels at 0.1 m): the lazy field's construction
// (rasterising the occupancy, Arg 0), and every tile on top of it (Arg 1: the whole field,
// what a planner touching everything would pay); MiB = the field's bytes afterwards.
void BM_FieldBuild2km(benchmark::State& state) {
  static const morphplan::Scene scene = [] {
    morphplan::SceneGeneratorOptions o;
    o.length = 2000.0;
    return morphplan::generateScene("narrow_gaps", 1, o);
  }();
  for (auto _ : state) {
    const morphplan::DistanceField field(*scene.octree, scene.bounds, scene.resolution);
    if (state.range(0) == 1) {
      const Eigen::Vector3i& n = field.dimensions();
      for (int x = 0; x < n.x(); x += 32)
        for (int y = 0; y < n.y(); y += 32)
          for (int z = 0; z < n.z(); z += 32) benchmark::DoNotOptimize(field.voxelDistance(x, y, z));
    }
    state.counters["MiB"] = static_cast<double>(field.allocatedBytes()) / 1048576.0;
    state.counters["tiles"] = static_cast<double>(field.tilesReady());
  }
}
BENCHMARK(BM_FieldBuild2km)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
