#include "bench/fly_bench.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>

#include "core/errors.h"
#include "core/robot_model.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/pipeline_config.h"

namespace morphplan {

namespace {

// "[#####.....] 5/10" of the runs this shard flies.
void progressBar(std::ostream& out, std::size_t done, std::size_t total, const std::string& line) {
  constexpr int kWidth = 30;
  const int filled = total == 0 ? kWidth : static_cast<int>(kWidth * done / total);
  out << '[' << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done << '/' << total
      << ' ' << line << '\n';
}

FlightOptions flightOptionsFor(const FlyBenchOptions& o, std::uint64_t seed) {
  FlightOptions f;
  f.sensorPath = o.sensorPath;
  f.seed = seed;
  f.maxFlightTimeS = o.maxFlightTimeS;
  f.disturbances = o.disturbances;
  f.controllerType = o.controller;
  return f;
}

struct LoadedPipeline {
  PipelineConfig config;
  std::unique_ptr<PluginRegistry> registry;
};

std::vector<LoadedPipeline> loadPipelines(const std::vector<std::string>& paths) {
  if (paths.empty()) throw InputError("--pipelines", "no pipeline to compare");
  std::vector<LoadedPipeline> out;
  for (const std::string& path : paths) {
    LoadedPipeline p{loadPipeline(path), std::make_unique<PluginRegistry>(makeBuiltinRegistry())};
    loadPipelinePlugins(p.config, *p.registry);
    out.push_back(std::move(p));
  }
  return out;
}

std::size_t ownedRuns(const FlyBenchOptions& o, std::size_t pipelines) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(o.runs) * pipelines; ++k) n += o.shard.owns(k) ? 1 : 0;
  return n;
}

}  // namespace

std::vector<FlyBenchResult> runFlyBench(const FlyBenchOptions& options, std::ostream& progress) {
  if (options.runs < 1) throw InputError("--runs", "must be at least 1");
  const RobotModelPtr robot = RobotModel::loadDefault();
  const std::vector<LoadedPipeline> pipelines = loadPipelines(options.pipelines);
  const std::size_t total = ownedRuns(options, pipelines.size());
  std::vector<FlyBenchResult> results;
  std::size_t k = 0;
  for (int s = 0; s < options.runs; ++s) {
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(s);
    ScenePtr scene;  // generated only when one of its runs is ours
    for (const LoadedPipeline& p : pipelines) {
      if (!options.shard.owns(k++)) continue;
      if (!scene)
        scene = std::make_shared<const Scene>(generateScene(options.preset, seed, options.sceneOptions));
      const auto t0 = std::chrono::steady_clock::now();
      FlyBenchResult r;
      r.run = k - 1;
      r.seed = seed;
      r.pipeline = p.config.name;
      r.summary = runFlight(scene, robot, p.config, *p.registry, flightOptionsFor(options, seed));
      r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      results.push_back(r);
      std::ostringstream line;
      line << "seed " << seed << ' ' << r.pipeline << ": " << r.summary.status << ", "
           << r.summary.timeToGoalS << " s simulated, " << r.wallSeconds << " s wall";
      progressBar(progress, results.size(), total, line.str());
    }
  }
  return results;
}

std::string flyBenchCsv(const std::vector<FlyBenchResult>& results) {
  std::ostringstream os;
  os << std::setprecision(6)
     << "run,seed,pipeline,status,time_to_goal_s,path_length_m,min_true_clearance_m,collisions,replans,"
        "safe_stops,replan_latency_p99_s,map_update_p99_s,known_fraction\n";
  for (const auto& r : results) {
    const FlightSummary& f = r.summary;
    os << r.run << ',' << r.seed << ',' << r.pipeline << ',' << f.status << ',' << f.timeToGoalS << ','
       << f.pathLengthM << ',' << f.minTrueClearanceM << ',' << f.collisions << ',' << f.replans << ','
       << f.safeStops << ',' << f.replanLatencyP99S << ',' << f.mapUpdateP99S << ',' << f.knownFraction
       << '\n';
  }
  return os.str();
}

namespace {

struct PipelineTotals {
  int runs = 0, reached = 0, collided = 0, safeStops = 0;
  double timeToGoalSum = 0.0, worstReplanP99 = 0.0;
};

}  // namespace

std::string flyBenchMarkdown(const std::vector<FlyBenchResult>& results, const FlyBenchOptions& options) {
  std::map<std::string, PipelineTotals> totals;
  std::vector<std::string> order;
  for (const auto& r : results) {
    if (!totals.count(r.pipeline)) order.push_back(r.pipeline);
    PipelineTotals& t = totals[r.pipeline];
    ++t.runs;
    const bool reached = r.summary.status == "goal_reached";
    t.reached += reached ? 1 : 0;
    t.collided += r.summary.collisions > 0 ? 1 : 0;
    t.safeStops += r.summary.safeStops;
    if (reached) t.timeToGoalSum += r.summary.timeToGoalS;
    t.worstReplanP99 = std::max(t.worstReplanP99, r.summary.replanLatencyP99S);
  }
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "# Flight (" << options.preset << ")\n\n"
     << options.runs << " scenes from seed " << options.seed << "; controller `" << options.controller
     << "`, disturbances `" << options.disturbanceSource << "`, sensor `" << options.sensorPath << "`.\n\n";
  if (options.shard.count > 1) os << "Shard " << options.shard.text() << " only.\n\n";
  os << "| pipeline | runs | reached | runs with a true collision | mean time to goal (s) | worst replan p99 "
        "(ms) "
        "| safe stops |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& name : order) {
    const PipelineTotals& t = totals[name];
    os << "| " << name << " | " << t.runs << " | " << t.reached << " (" << 100.0 * t.reached / t.runs
       << " %) | " << t.collided << " | ";
    if (t.reached > 0)
      os << t.timeToGoalSum / t.reached;
    else
      os << "-";
    os << " | " << 1000.0 * t.worstReplanP99 << " | " << t.safeStops << " |\n";
  }
  return os.str();
}

std::vector<BenchFile> flyBenchOutputs(const std::vector<FlyBenchResult>& results,
                                       const FlyBenchOptions& options) {
  return {{"fly.csv", flyBenchCsv(results)}, {"fly.md", flyBenchMarkdown(results, options)}};
}

}  // namespace morphplan
