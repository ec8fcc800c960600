// `morphplan bench dynamic`: crossing scenes at each obstacle speed, planned with each pipeline
// and the ignore-motion baseline; dynamic_runs.csv, dynamic.csv, dynamic.md, shard.yaml.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/command.h"
#include "app/commands/bench_output.h"
#include "bench/dynamic_bench.h"
#include "bench/dynamic_sensed.h"
#include "bench/table1_bench.h"
#include "collision/field_cache.h"
#include "core/errors.h"

namespace morphplan::app {
namespace {

struct DynamicArgs {
  int runs = 20;
  std::uint64_t seed = 1;
  std::string speeds = "0,0.5,1.0,1.5", pipelines, out, shard = "1/1";
  int movingObstacles = -1;
  std::optional<std::string> cache;
  /** The sensed variant (flights). */
  bool sensed = false, sensedOnly = false;
  std::string sensor, flyMotion = "sensed";
  DynamicSensedOptions sensedOptions;
};

std::vector<double> parseSpeeds(const std::string& text) {
  std::vector<double> out;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v) || v < 0.0 || v > 10.0)
      throw InputError("--speeds", "expected comma-separated speeds in [0, 10] m/s, got '" + item + "'");
    out.push_back(v);
  }
  if (out.empty()) throw InputError("--speeds", "expected at least one speed");
  return out;
}

int runDynamicCommand(const DynamicArgs& a) {
  DynamicBenchOptions o;
  if (a.runs < 1 || a.runs > 100000) throw InputError("--runs", "must be in [1, 100000]");
  if (a.movingObstacles < -1 || a.movingObstacles > 100)
    throw InputError("--moving-obstacles", "must be -1 or in [0, 100]");
  o.runs = a.runs;
  o.seed = a.seed;
  o.speeds = parseSpeeds(a.speeds);
  o.movingObstacles = a.movingObstacles;
  o.shard = parseShard(a.shard);
  std::stringstream list(a.pipelines);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) o.pipelines.push_back(item);
  if (!a.pipelines.empty() && o.pipelines.empty())
    throw InputError("--pipelines", "expected a comma-separated list of pipelines");
  o.progress = &std::cerr;
  o.cacheDir = resolveCacheDir(a.cache);
  makeOutputDir(a.out);
  if (a.sensed || a.sensedOnly) {
    DynamicSensedOptions s = a.sensedOptions;
    s.moving.motion = parseObstacleMotion(a.flyMotion, "--fly-motion");
    s.sensorPath =
        a.sensor.empty()
            ? (std::filesystem::path(defaultPipelineDir()).parent_path() / "sensors/depth_camera.yaml")
                  .string()
            : a.sensor;
    if (!(s.maxFlightTimeS > 0.0)) throw InputError("--max-time", "must be > 0");
    s.moving.validate();
    if (o.shard.count > 1) throw InputError("--sensed", "the sensed flights are not sharded");
    const std::vector<BenchFile> files = dynamicSensedOutputs(s, runDynamicSensed(o, s));
    writeBenchFiles(a.out, files);
    std::cout << files.back().content;
    if (a.sensedOnly) return 0;
  }
  const DynamicRuns runs = runDynamicBench(o);
  const std::vector<BenchFile> files = dynamicOutputs(o, runs);
  writeBenchFiles(a.out, files);
  std::cout << dynamicMarkdown(dynamicRows(runs), o);
  return 0;
}

CommandRegistrar reg(
    {"bench", "dynamic", "Moving obstacles: crossing scenes per obstacle speed, known motion vs ignored",
     [](CLI::App& cmd) {
       auto a = std::make_shared<DynamicArgs>();
       cmd.add_option("--runs", a->runs, "Scenes per speed (default 20)");
       cmd.add_option("--seed", a->seed, "First scene seed (default 1)");
       cmd.add_option("--speeds", a->speeds, "Comma-separated obstacle speeds, m/s (default 0,0.5,1.0,1.5)");
       cmd.add_option("--pipelines", a->pipelines,
                      "Comma-separated pipeline files or names of configs/pipelines (default: "
                      "shape_adaptive,max_size,min_size; the first also runs ignoring the motion)");
       cmd.add_option("--moving-obstacles", a->movingObstacles, "Moving obstacles per scene (default: 3)");
       cmd.add_option("--out", a->out, "Output directory")->required();
       addShardOption(cmd, a->shard);
       cmd.add_flag("--sensed", a->sensed,
                    "Also fly every scene with sensed moving obstacles (fly --prior full of the static map)");
       cmd.add_flag("--sensed-only", a->sensedOnly, "Only the sensed flights");
       cmd.add_option("--fly-motion", a->flyMotion,
                      "Sensed flights: sensed (default) or known (the true motion, for comparison)");
       cmd.add_option("--sensor", a->sensor,
                      "Sensed: range sensor YAML (default configs/sensors/depth_camera.yaml)");
       cmd.add_option("--max-time", a->sensedOptions.maxFlightTimeS,
                      "Sensed: simulated time per flight, s (60)");
       cmd.add_option("--inflation-growth", a->sensedOptions.moving.inflationGrowthMps,
                      "Sensed: inflation growth with prediction time, m/s (0.3)");
       cmd.add_option("--prediction-horizon", a->sensedOptions.moving.predictionHorizonS,
                      "Sensed: prediction time whose inflation a plan uses, s (0.5)");
       cmd.add_option("--cache", a->cache, "Distance-field cache folder (default: $MORPHPLAN_CACHE_DIR)");
       return std::function<int()>([a] { return runDynamicCommand(*a); });
     }});

}  // namespace
}  // namespace morphplan::app
