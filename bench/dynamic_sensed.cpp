#include "bench/dynamic_sensed.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

#include "bench/table1_bench.h"
#include "core/errors.h"
#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;

/** Per pipeline and speed: what the table shows. Prediction errors are pooled as
 *  sample-weighted means of the flights' means and the worst p95 / max. */
struct Row {
  int runs = 0, reached = 0, collisions = 0;
  double timeSum = 0.0, latencyP50Sum = 0.0, latencyP99Max = 0.0;
  double errorWeighted = 0.0, p95Max = 0.0, errorMax = 0.0;
  std::size_t samples = 0, escapes = 0;
};

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace

std::vector<DynamicSensedRun> runDynamicSensed(const DynamicBenchOptions& bench,
                                               const DynamicSensedOptions& o) {
  if (o.sensorPath.empty()) throw InputError("--sensor", "the sensed variant needs a sensor");
  o.moving.validate();
  std::vector<std::string> items = bench.pipelines;
  if (items.empty()) items = {"shape_adaptive", "max_size", "min_size"};
  PluginRegistry registry = makeBuiltinRegistry();
  std::vector<PipelineConfig> pipelines;
  for (const std::string& item : items) {
    pipelines.push_back(loadPipeline(pipelineItemPath(item)));
    if (pipelines.back().name.empty()) pipelines.back().name = fs::path(item).stem().string();
    loadPipelinePlugins(pipelines.back(), registry);
  }
  const RobotModelPtr robot = RobotModel::loadDefault();
  std::vector<DynamicSensedRun> runs;
  const int total = bench.runs * static_cast<int>(bench.speeds.size() * pipelines.size());
  for (double speed : bench.speeds)
    for (int k = 0; k < bench.runs; ++k) {
      const std::uint64_t seed = bench.seed + static_cast<std::uint64_t>(k);
      SceneGeneratorOptions gen;
      gen.movingObstacles = bench.movingObstacles;
      gen.obstacleSpeedMps = speed;
      const ScenePtr scene = std::make_shared<const Scene>(generateScene("crossing", seed, gen));
      for (const PipelineConfig& pipeline : pipelines) {
        FlightOptions f;
        f.sensorPath = o.sensorPath;
        f.prior = FlightOptions::Prior::Full;  // the static map: the octree holds no moving shape
        f.seed = seed;
        f.maxFlightTimeS = o.maxFlightTimeS;
        f.controllerType = o.controller;
        f.movingObstacles = o.moving;
        if (f.movingObstacles.motion == SensedObstacleOptions::Motion::Auto)
          f.movingObstacles.motion = SensedObstacleOptions::Motion::Sensed;
        runs.push_back({seed, speed, pipeline.name, runFlight(scene, robot, pipeline, registry, f)});
        if (bench.progress)
          *bench.progress << "\rsensed flights " << runs.size() << "/" << total
                          << (static_cast<int>(runs.size()) == total ? "\n" : "") << std::flush;
      }
    }
  return runs;
}

std::vector<BenchFile> dynamicSensedOutputs(const DynamicSensedOptions& o,
                                            const std::vector<DynamicSensedRun>& runs) {
  std::ostringstream csv;
  csv << "seed,speed_mps,pipeline,status,collisions,time_to_goal_s,replans,failed_replans,safe_stops,"
         "replan_p50_s,replan_p99_s,tracks,prediction_samples,prediction_error_mean_m,prediction_error_p95_m,"
         "prediction_error_max_m,wrong_fraction\n";
  std::vector<std::pair<std::string, double>> order;
  std::map<std::pair<std::string, double>, Row> rows;
  for (const DynamicSensedRun& r : runs) {
    const FlightSummary& s = r.summary;
    const SensedObstacleReport rep = s.sensedObstacles.value_or(SensedObstacleReport{});
    const PredictionErrorStats& e = rep.errors;
    csv << r.seed << "," << r.speedMps << "," << r.pipeline << "," << s.status << "," << s.collisions << ","
        << s.timeToGoalS << "," << s.replans << "," << s.failedReplans << "," << s.safeStops << ","
        << s.replanLatencyP50S << "," << s.replanLatencyP99S << "," << rep.tracks << "," << e.samples << ","
        << e.meanM << "," << e.p95M << "," << e.maxM << "," << e.shapeEscapeFraction() << "\n";
    const auto key = std::make_pair(r.pipeline, r.speedMps);
    if (!rows.count(key)) order.push_back(key);
    Row& row = rows[key];
    ++row.runs;
    row.collisions += s.collisions;
    if (s.status == "goal_reached") {
      ++row.reached;
      row.timeSum += s.timeToGoalS;
    }
    row.latencyP50Sum += s.replanLatencyP50S;
    row.latencyP99Max = std::max(row.latencyP99Max, s.replanLatencyP99S);
    row.errorWeighted += e.meanM * static_cast<double>(e.samples);
    row.samples += e.samples;
    row.escapes += e.shapeEscapes;
    row.p95Max = std::max(row.p95Max, e.p95M);
    row.errorMax = std::max(row.errorMax, e.maxM);
  }
  const std::string motion = o.moving.motion == SensedObstacleOptions::Motion::Known ? "fly known" : "sensed";
  std::ostringstream md;
  md << "| pipeline | speed (m/s) | reached | true collisions | time to goal (s) | replan p50 mean / worst "
        "p99 (s) "
        "| prediction error mean / worst p95 / max (m) | wrong |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& key : order) {
    const Row& r = rows[key];
    md << "| " << key.first << " " << motion << " | " << fixed(key.second, 1) << " | " << r.reached << "/"
       << r.runs << " | " << r.collisions << " | " << (r.reached ? fixed(r.timeSum / r.reached, 2) : "-")
       << " | " << fixed(r.latencyP50Sum / r.runs, 4) << " / " << fixed(r.latencyP99Max, 3) << " | "
       << (r.samples ? fixed(r.errorWeighted / static_cast<double>(r.samples), 3) : "-") << " / "
       << fixed(r.p95Max, 3) << " / " << fixed(r.errorMax, 3) << " | "
       << (r.samples
               ? fixed(100.0 * static_cast<double>(r.escapes) / static_cast<double>(r.samples), 1) + " %"
               : "-")
       << " |\n";
  }
  md << "\n"
     << motion << ": `fly --prior full` (the static map) with the " << fs::path(o.sensorPath).stem().string()
     << ", controller " << o.controller << ", inflation growth " << o.moving.inflationGrowthMps
     << " m/s, prediction horizon " << o.moving.predictionHorizonS << " s, obstacle speed bound "
     << o.moving.maxObstacleSpeedMps
     << " m/s. Wrong = scored predictions whose truth left the inflated shape.\n";
  return {{"dynamic_sensed_runs.csv", csv.str()}, {"dynamic_sensed.md", md.str()}};
}

}  // namespace morphplan
