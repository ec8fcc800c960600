// `morphplan bench fly`: shape-adaptive vs max-size vs min-size flights (sensing, replanning,
// safe stop) over the same seeded scenes.
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/command.h"
#include "app/commands/bench_output.h"
#include "bench/fly_bench.h"
#include "bench/table1_bench.h"
#include "core/errors.h"
#include "sim/disturbances.h"

namespace morphplan::app {
namespace {

struct BenchFlyArgs {
  int runs = 10;
  std::string seed = "1", preset = "narrow_gaps", pipelines, sensor, controller = "geometric", disturbances,
              prior = "none", heading = "fixed", out;
  double lengthM = 0.0, maxTimeS = 120.0;
};

/** "a,b,c" as paths: a bare name is configs/pipelines/<name>.yaml. */
std::vector<std::string> pipelinePaths(const std::string& list) {
  std::vector<std::string> paths;
  std::stringstream ss(list.empty() ? std::string("shape_adaptive,max_size,min_size") : list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) throw InputError("--pipelines", "empty name in '" + list + "'");
    const bool bare = item.find('/') == std::string::npos && item.find(".yaml") == std::string::npos;
    paths.push_back(bare ? (std::filesystem::path(defaultPipelineDir()) / (item + ".yaml")).string() : item);
  }
  return paths;
}

int runBenchFly(const BenchFlyArgs& a) {
  FlyBenchOptions o;
  if (a.runs < 1 || a.runs > 100000) throw InputError("--runs", "must be in [1, 100000]");
  o.runs = a.runs;
  o.seed = parseSeed(a.seed, "--seed");
  o.preset = a.preset;
  if (a.lengthM < 0.0) throw InputError("--length", "must be >= 0");
  o.lengthM = a.lengthM;
  o.pipelines = pipelinePaths(a.pipelines);
  if (a.prior == "full")
    o.flight.prior = FlightOptions::Prior::Full;
  else if (a.prior != "none")
    throw InputError("--prior", "expected none or full, got '" + a.prior + "'");
  o.flight.sensorPath = a.sensor;
  if (a.sensor.empty() && o.flight.prior == FlightOptions::Prior::None)
    o.flight.sensorPath =
        (std::filesystem::path(defaultPipelineDir()).parent_path() / "sensors/depth_camera.yaml").string();
  o.flight.controllerType = a.controller;
  o.flight.lookWhereYouGo = parseHeading(a.heading);
  if (!(a.maxTimeS > 0.0)) throw InputError("--max-time", "must be > 0");
  o.flight.maxFlightTimeS = a.maxTimeS;
  if (!a.disturbances.empty()) o.flight.disturbances = loadDisturbances(a.disturbances);
  o.progress = &std::cerr;
  makeOutputDir(a.out);
  const std::vector<FlyBenchRun> runs = runFlyBench(o);
  const std::vector<BenchFile> files = flyBenchOutputs(o, runs);
  writeBenchFiles(a.out, files);
  std::cout << benchFile(files, "fly.md");
  return 0;
}

static CommandRegistrar reg(
    {"bench", "fly", "Flights with sensing and replanning: adaptive vs max-size vs min-size",
     [](CLI::App& cmd) {
       auto a = std::make_shared<BenchFlyArgs>();
       cmd.add_option("--runs", a->runs, "Number of seeded scenes (default 10)");
       cmd.add_option("--seed", a->seed, "First scene seed (default 1)");
       cmd.add_option("--preset", a->preset, "narrow_gaps (default) or pillars");
       cmd.add_option("--length", a->lengthM, "Scene length along x, m (default: the preset's)");
       cmd.add_option(
           "--pipelines", a->pipelines,
           "Comma-separated pipeline names or YAML paths (default shape_adaptive,max_size,min_size)");
       cmd.add_option("--sensor", a->sensor, "Range sensor YAML (default configs/sensors/depth_camera.yaml)");
       cmd.add_option("--controller", a->controller, "Controller name (default geometric)");
       cmd.add_option("--disturbances", a->disturbances, "Disturbance YAML");
       cmd.add_option("--prior", a->prior, "none (default) or full");
       cmd.add_option("--heading", a->heading, "Yaw schedule: fixed (default) or look");
       cmd.add_option("--max-time", a->maxTimeS, "Simulated time per flight before timeout, s (120)");
       cmd.add_option("--out", a->out, "Output directory")->required();
       return std::function<int()>([a] { return runBenchFly(*a); });
     }});

}  // namespace
}  // namespace morphplan::app
