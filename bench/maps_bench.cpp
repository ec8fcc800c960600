#include "bench/maps_bench.h"

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <limits>

#include "bench/maps_pairs.h"
#include "bench/table1_bench.h"
#include "core/errors.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "pipeline/planning_query.h"
#include "pipeline/reachability_precheck.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** Arc length and smallest radius of a trajectory. */
struct TrajectoryShape {
  double lengthM = 0.0;
  double minRadiusM = 0.0;
};

// 5 ms steps: at most 1 cm of travel at 2 m/s, the fastest limit of the shipped pipelines.
constexpr double kSampleStepS = 0.005;

TrajectoryShape trajectoryShape(const PiecewiseTrajectory& trajectory, double yaw) {
  TrajectoryShape out;
  out.minRadiusM = std::numeric_limits<double>::infinity();
  const std::vector<FlatSample> samples = sampleTrajectory(trajectory, kSampleStepS, yaw);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    out.minRadiusM = std::min(out.minRadiusM, samples[k].r);
    if (k > 0) out.lengthM += (samples[k].p - samples[k - 1].p).norm();
  }
  return out;
}

/** The bench's own look at a verified plan: every 5 ms pose, tilted as flown, under FCL. */
bool recheckTrajectory(const FclCollisionChecker& checker, const PiecewiseTrajectory& trajectory,
                       double yaw) {
  for (const FlatSample& s : sampleTrajectory(trajectory, kSampleStepS, yaw)) {
    BodyPose pose;
    pose.position = s.p;
    pose.radius = s.r;
    pose.rotation = Eigen::Quaterniond(s.q(0), s.q(1), s.q(2), s.q(3)).normalized().toRotationMatrix();
    if (checker.inCollision(pose) || checker.payloadInCollision(pose)) return false;
  }
  return !trajectory.empty();
}

void checkOptions(const MapsBenchOptions& o) {
  if (o.pairs < 1) throw InputError("--pairs", "must be at least 1");
  if (!std::isfinite(o.minDistanceM) || o.minDistanceM < 0.0)
    throw InputError("--min-distance", "must be a finite distance >= 0 m");
  if (o.clearanceM && (!std::isfinite(*o.clearanceM) || *o.clearanceM < 0.0))
    throw InputError("--clearance", "must be a finite distance >= 0 m");
  if (o.cacheDir) {
    std::error_code ec;
    if (o.cacheDir->empty()) throw InputError("--cache", "expected a folder");
    if (fs::exists(*o.cacheDir, ec) && !fs::is_directory(*o.cacheDir, ec))
      throw InputError("--cache", "'" + *o.cacheDir + "' exists and is not a folder");
  }
}

/** A pipeline with its registry and the problem (collision models built once) every pair reuses. */
struct PreparedPipeline {
  PipelineConfig config;
  PluginRegistry registry;
  PlanningProblem problem;
};

PreparedPipeline preparePipeline(const std::string& item, const ScenePtr& scene, const RobotModelPtr& robot,
                                 const MapsBenchOptions& options, const MapsBenchPair& anyPair) {
  PreparedPipeline p{loadPipeline(pipelineItemPath(item)), makeBuiltinRegistry(), {}};
  loadPipelinePlugins(p.config, p.registry);
  QueryOverrides overrides;
  overrides.start = anyPair.start;
  overrides.goal = anyPair.goal;
  overrides.cacheDir = options.cacheDir;
  p.problem = makePlanningProblem(scene, robot, p.config, overrides);
  return p;
}

/** The problem of one pair: the prepared query with this pair's start, goal and seed. */
PlanningProblem pairProblem(const PlanningProblem& base, const MapsBenchPair& pair, std::uint64_t seed) {
  PlanningProblem p = base;
  p.startPosition = pair.start;
  p.goalPosition = pair.goal;
  p.seed = seed + pair.id;
  return p;
}

/** Connectivity at r_min (what the shape-adaptive robot can reach), as the pipeline's pre-check. */
void classify(MapsBenchPair& pair, const PlanningProblem& base) {
  PlanningProblem p = pairProblem(base, pair, 0);
  p.radiusMode = RadiusMode::Adaptive;
  const double tol = std::max(0.0, VerificationOptions{}.radiusTolerance) + 1e-6;
  const ReachabilityResult r = checkProblemReachability(p, p.robot->minRadius() - tol);
  pair.verdict = toString(r.verdict);
  pair.reachable = r.reachable();
  pair.reachTimeS = r.wallTimeS;
}

MapsBenchRow planPair(const PreparedPipeline& pipeline, const MapsBenchPair& pair, std::uint64_t seed) {
  const PlanningProblem problem = pairProblem(pipeline.problem, pair, seed);
  const PlanRunResult run = runPlanPipeline(problem, pipeline.config, pipeline.registry);
  const PlanRecord& rec = run.record;
  MapsBenchRow row;
  row.pair = pair.id;
  row.pipeline = pipeline.config.name;
  row.status = rec.status;
  row.message = rec.message;
  row.timings = rec.timings.value_or(StageTimings{});
  row.timings.totalS = rec.wallTimeS;
  row.attempts = rec.attempts;
  row.pathLengthM = row.minRadiusM = std::nan("");
  if (run.success()) {
    const TrajectoryShape shape = trajectoryShape(rec.trajectory, rec.yaw);
    row.pathLengthM = shape.lengthM;
    row.minRadiusM = shape.minRadiusM;
    row.recheckFree = recheckTrajectory(*problem.collision.checker, rec.trajectory, rec.yaw);
  }
  return row;
}

void drawProgress(std::ostream& out, std::size_t done, std::size_t total, const std::string& what) {
  const int width = 30;
  const int filled = static_cast<int>(width * done / std::max<std::size_t>(1, total));
  out << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/" << total
      << " " << what << "          " << std::flush;
}

void stamp(MapsBenchResult& result) {
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  result.startedAt = buf;
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  result.host = host;
}

}  // namespace

MapsBenchResult runMapsBench(const MapsBenchOptions& options, std::ostream& progress) {
  checkOptions(options);
  const auto t0 = Clock::now();
  MapsBenchResult result;
  stamp(result);
  const ScenePtr scene = loadScene(options.map);
  result.mapName = scene->name;
  const RobotModelPtr robot = RobotModel::loadDefault();
  std::vector<std::string> items = options.pipelines;
  if (items.empty()) items = {"shape_adaptive", "max_size", "min_size"};
  for (const std::string& item : items) pipelineItemPath(item);  // every name checked before any work

  // The first pipeline's field serves the sampling and the connectivity check: both depend on the
  // map alone (at that pipeline's field settings), not on the radius mode.
  std::vector<PreparedPipeline> prepared;
  const MapsBenchPair probe{0, scene->bounds.min + 0.5 * scene->bounds.size(),
                            scene->bounds.min + 0.5 * scene->bounds.size()};
  prepared.push_back(preparePipeline(items.front(), scene, robot, options, probe));
  const PlanningProblem& first = prepared.front().problem;
  PairSampling sampling;
  sampling.count = static_cast<std::size_t>(options.pairs);
  sampling.seed = options.seed;
  sampling.minDistanceM = options.minDistanceM;
  sampling.clearanceM =
      options.clearanceM.value_or(robot->maxRadius() + prepared.front().config.safetyMargin);
  result.clearanceM = sampling.clearanceM;
  result.minDistanceM = options.minDistanceM;
  // Every shard draws every pair (cheap, and the same pairs), but keeps and classifies its own.
  for (MapsBenchPair& pair :
       sampleFreePairs(*scene, *first.collision.field, sampling, options.map, result.draws))
    if (options.shard.owns(pair.id)) result.pairs.push_back(pair);
  for (MapsBenchPair& pair : result.pairs) classify(pair, first);
  for (std::size_t k = 1; k < items.size(); ++k)
    prepared.push_back(preparePipeline(items[k], scene, robot, options, probe));
  for (const PreparedPipeline& p : prepared) result.pipelines.push_back(p.config.name);

  std::size_t done = 0;
  const std::size_t total = result.pairs.size() * prepared.size();
  for (const MapsBenchPair& pair : result.pairs) {
    for (const PreparedPipeline& p : prepared) {
      if (options.progress)
        drawProgress(progress, done, total, p.config.name + " pair " + std::to_string(pair.id));
      result.rows.push_back(planPair(p, pair, options.seed));
      ++done;
    }
  }
  if (options.progress) drawProgress(progress, done, total, "done\n");
  result.totalTimeS = secondsSince(t0);
  return result;
}

}  // namespace morphplan
