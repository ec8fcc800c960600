#include "bench/fly_bench.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "core/errors.h"
#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"

namespace morphplan {
namespace {

void progressBar(std::ostream* out, int done, int total) {
  if (!out) return;
  const int width = 30, filled = total > 0 ? width * done / total : width;
  *out << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/"
       << total << std::flush;
  if (done == total) *out << "\n";
}

std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

}  // namespace

std::vector<FlyBenchRun> runFlyBench(const FlyBenchOptions& options) {
  if (options.runs < 1) throw InputError("--runs", "must be >= 1");
  if (options.preset != "narrow_gaps" && options.preset != "pillars")
    throw InputError("--preset", "expected narrow_gaps or pillars, got '" + options.preset + "'");
  if (options.pipelines.empty()) throw InputError("--pipelines", "no pipeline given");
  std::vector<PipelineConfig> pipelines;
  PluginRegistry registry = makeBuiltinRegistry();
  for (const std::string& path : options.pipelines) {
    pipelines.push_back(loadPipeline(path));
    loadPipelinePlugins(pipelines.back(), registry);
  }
  const RobotModelPtr robot = RobotModel::loadDefault();
  SceneGeneratorOptions generator;
  generator.rMin = robot->minRadius();
  generator.rMax = robot->maxRadius();
  if (options.lengthM > 0.0) generator.length = options.lengthM;
  std::vector<FlyBenchRun> runs;
  const int total = options.runs * static_cast<int>(pipelines.size());
  progressBar(options.progress, 0, total);
  for (int k = 0; k < options.runs; ++k) {
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(k);
    const ScenePtr scene = std::make_shared<const Scene>(generateScene(options.preset, seed, generator));
    for (const PipelineConfig& pipeline : pipelines) {
      FlightOptions flight = options.flight;
      flight.seed = seed;
      runs.push_back({k, seed, pipeline.name, runFlight(scene, robot, pipeline, registry, flight)});
      progressBar(options.progress, static_cast<int>(runs.size()), total);
    }
  }
  return runs;
}

std::vector<FlyBenchRow> flyBenchRows(const FlyBenchOptions& options, const std::vector<FlyBenchRun>& runs) {
  std::vector<std::string> names;
  for (const FlyBenchRun& r : runs)
    if (std::find(names.begin(), names.end(), r.pipeline) == names.end()) names.push_back(r.pipeline);
  // Runs (scene indices) where every pipeline reached the goal: the like-for-like times.
  std::map<int, int> reachedBy;
  for (const FlyBenchRun& r : runs)
    if (r.summary.status == "goal_reached") ++reachedBy[r.run];
  std::vector<FlyBenchRow> rows;
  for (const std::string& name : names) {
    FlyBenchRow row;
    row.pipeline = name;
    double sumT = 0.0, sumCommon = 0.0, sumStops = 0.0;
    for (const FlyBenchRun& r : runs) {
      if (r.pipeline != name) continue;
      const FlightSummary& s = r.summary;
      ++row.runs;
      sumStops += s.safeStops;
      row.totalCollisions += s.collisions;
      if (s.collisions > 0) ++row.collisionRuns;
      row.worstReplanP99S = std::max(row.worstReplanP99S, s.replanLatencyP99S);
      if (s.status != "goal_reached") continue;
      ++row.reached;
      sumT += s.timeToGoalS;
      if (reachedBy[r.run] == static_cast<int>(names.size())) {
        ++row.commonRuns;
        sumCommon += s.timeToGoalS;
      }
    }
    row.meanTimeToGoalS = row.reached ? sumT / row.reached : 0.0;
    row.commonTimeToGoalS = row.commonRuns ? sumCommon / row.commonRuns : 0.0;
    row.meanSafeStops = row.runs ? sumStops / row.runs : 0.0;
    rows.push_back(row);
  }
  (void)options;
  return rows;
}

std::vector<BenchFile> flyBenchOutputs(const FlyBenchOptions& options, const std::vector<FlyBenchRun>& runs) {
  std::ostringstream perRun;
  perRun << "run,seed,pipeline,status,time_to_goal_s,path_length_m,min_true_clearance_m,collisions,replans,"
            "failed_replans,safe_stops,replan_p50_s,replan_p99_s,map_update_p50_s,map_update_p99_s,known_"
            "fraction\n";
  for (const FlyBenchRun& r : runs) {
    const FlightSummary& s = r.summary;
    perRun << r.run << ',' << r.seed << ',' << r.pipeline << ',' << s.status << ',' << fixed(s.timeToGoalS, 3)
           << ',' << fixed(s.pathLengthM, 3) << ',' << fixed(s.minTrueClearanceM, 4) << ',' << s.collisions
           << ',' << s.replans << ',' << s.failedReplans << ',' << s.safeStops << ','
           << fixed(s.replanLatencyP50S, 4) << ',' << fixed(s.replanLatencyP99S, 4) << ','
           << fixed(s.mapUpdateP50S, 4) << ',' << fixed(s.mapUpdateP99S, 4) << ','
           << fixed(s.knownFraction, 4) << '\n';
  }
  const std::vector<FlyBenchRow> rows = flyBenchRows(options, runs);
  std::ostringstream csv, md;
  csv << "pipeline,runs,reached,success_rate,collision_runs,collisions,mean_time_to_goal_s,common_runs,"
         "common_time_to_goal_s,worst_replan_p99_s,mean_safe_stops\n";
  md << "| pipeline | runs | reached | collisions (runs) | time to goal, s (all reached) | time to goal, s ("
        "reached by all, n) | replan p99, s (worst run) | safe stops / run "
        "|\n|---|---|---|---|---|---|---|---|\n";
  for (const FlyBenchRow& r : rows) {
    const double rate = r.runs ? double(r.reached) / r.runs : 0.0;
    csv << r.pipeline << ',' << r.runs << ',' << r.reached << ',' << fixed(rate, 4) << ',' << r.collisionRuns
        << ',' << r.totalCollisions << ',' << fixed(r.meanTimeToGoalS, 3) << ',' << r.commonRuns << ','
        << fixed(r.commonTimeToGoalS, 3) << ',' << fixed(r.worstReplanP99S, 4) << ','
        << fixed(r.meanSafeStops, 2) << '\n';
    md << "| " << r.pipeline << " | " << r.runs << " | " << r.reached << " (" << fixed(100.0 * rate, 1)
       << " %) | " << r.totalCollisions << " (" << r.collisionRuns << ") | " << fixed(r.meanTimeToGoalS, 2)
       << " | " << fixed(r.commonTimeToGoalS, 2) << " (" << r.commonRuns << ") | "
       << fixed(r.worstReplanP99S, 3) << " | " << fixed(r.meanSafeStops, 2) << " |\n";
  }
  md << "\n"
     << options.preset << ", " << options.runs << " scenes from seed " << options.seed << ", sensor "
     << (options.flight.sensorPath.empty() ? std::string("none")
                                           : std::filesystem::path(options.flight.sensorPath).stem().string())
     << ", controller " << options.flight.controllerType << ", prior "
     << (options.flight.prior == FlightOptions::Prior::Full ? "full" : "none") << ".\n";
  return {{"fly_runs.csv", perRun.str()}, {"fly.csv", csv.str()}, {"fly.md", md.str()}};
}

}  // namespace morphplan
