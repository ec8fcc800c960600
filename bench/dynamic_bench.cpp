#include "bench/dynamic_bench.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "bench/table1_bench.h"
#include "collision/moving_obstacle_fcl.h"
#include "core/errors.h"
#include "core/flatness.h"
#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;

void checkOptions(const DynamicBenchOptions& o) {
  if (o.runs < 1) throw InputError("--runs", "must be at least 1");
  if (o.speeds.empty()) throw InputError("--speeds", "needs at least one speed");
  for (double v : o.speeds)
    if (!std::isfinite(v) || v < 0.0 || v > 10.0)
      throw InputError("--speeds", "speeds must be in [0, 10] m/s");
  if (!(o.recheckStepS > 0.0) || !std::isfinite(o.recheckStepS))
    throw InputError("recheck step", "must be a positive number of seconds");
}

void progressBar(std::ostream* out, int done, int total) {
  if (!out) return;
  const int width = 30, filled = total > 0 ? width * done / total : width;
  *out << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/"
       << total << std::flush;
  if (done == total) *out << "\n";
}

struct Variant {
  std::string name;
  PipelineConfig config;
  bool ignoreMotion = false;
};

DynamicVariantRun runVariant(const Variant& v, const ScenePtr& scene, const RobotModelPtr& robot,
                             const PluginRegistry& registry, std::uint64_t seed,
                             const DynamicBenchOptions& o) {
  QueryOverrides overrides;
  overrides.seed = seed;
  overrides.cacheDir = o.cacheDir;
  const PlanningProblem problem = makePlanningProblem(scene, robot, v.config, overrides);
  PlanRunOptions options;
  options.ignoreDynamicObstacles = v.ignoreMotion;
  const PlanRunResult r = runPlanPipeline(problem, v.config, registry, options);
  DynamicVariantRun out;
  out.status = toString(r.record.status);
  out.success = r.success();
  out.failedCheck = r.record.status == PlanStatus::VerificationFailed ? r.verification.failedCheck : "";
  out.planningTimeS = r.record.wallTimeS;
  const PiecewiseTrajectory& traj = r.success() ? r.record.trajectory : r.optimizer.trajectory;
  out.hasTrajectory = !traj.empty() && (r.success() || r.optimizer.status == PlanStatus::Success);
  if (out.hasTrajectory) {
    out.timeToGoalS = traj.duration();
    out.trueCollision = recheckCollides(problem, traj, o.recheckStepS, r.record.yaw);
  }
  return out;
}

}  // namespace

bool recheckCollides(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory, double stepS,
                     double yaw) {
  if (trajectory.empty()) return false;
  BodyShape shape;
  if (problem.robot) shape.height = problem.robot->height();
  shape.payload = problem.payload;
  const std::unique_ptr<FclCollisionChecker> fixed =
      problem.scene ? std::make_unique<FclCollisionChecker>(*problem.scene, shape) : nullptr;
  const MovingObstacleFclChecker moving(
      problem.scene ? problem.scene->dynamicObstacles : std::vector<DynamicObstacle>{}, shape);
  const double T = trajectory.duration();
  const auto steps = static_cast<long>(std::ceil(T / stepS));
  for (long k = 0; k <= steps; ++k) {
    const double t = std::min(T, k * stepS);
    BodyPose pose;
    const Eigen::Vector4d s = trajectory.evaluate(t);
    pose.position = s.head<3>();
    pose.radius = s(3);
    pose.rotation = attitudeFromAcceleration(trajectory.evaluate(t, 2).head<3>(), yaw);
    if ((fixed && fixed->inCollision(pose)) || moving.firstContact(pose, problem.startTimeS + t)) return true;
  }
  return false;
}

DynamicRuns runDynamicBench(const DynamicBenchOptions& o) {
  checkOptions(o);
  std::vector<std::string> items = o.pipelines;
  if (items.empty()) items = {"shape_adaptive", "max_size", "min_size"};
  std::vector<Variant> variants;
  PluginRegistry registry = makeBuiltinRegistry();
  for (const std::string& item : items) {
    Variant v{"", loadPipeline(pipelineItemPath(item)), false};
    v.name = v.config.name.empty() ? fs::path(item).stem().string() : v.config.name;
    loadPipelinePlugins(v.config, registry);
    variants.push_back(std::move(v));
  }
  Variant baseline = variants.front();
  baseline.name += "+ignore_motion";
  baseline.ignoreMotion = true;
  variants.push_back(baseline);
  const RobotModelPtr robot = RobotModel::loadDefault();
  DynamicRuns out;
  for (const Variant& v : variants) out.variants.push_back(v.name);
  const std::size_t total = o.speeds.size() * static_cast<std::size_t>(o.runs);
  int mine = 0, done = 0;
  for (std::size_t k = 0; k < total; ++k) mine += o.shard.owns(k) ? 1 : 0;
  progressBar(o.progress, 0, mine);
  for (std::size_t k = 0; k < total; ++k) {
    if (!o.shard.owns(k)) continue;
    DynamicSceneRun scene;
    scene.run = k;
    scene.seed = o.seed + k % static_cast<std::size_t>(o.runs);
    scene.speedMps = o.speeds[k / static_cast<std::size_t>(o.runs)];
    SceneGeneratorOptions gen;
    gen.movingObstacles = o.movingObstacles;
    gen.obstacleSpeedMps = scene.speedMps;
    const ScenePtr map = std::make_shared<Scene>(generateScene("crossing", scene.seed, gen));
    for (const Variant& v : variants)
      scene.variants.push_back(runVariant(v, map, robot, registry, scene.seed, o));
    out.scenes.push_back(std::move(scene));
    progressBar(o.progress, ++done, mine);
  }
  return out;
}

}  // namespace morphplan
