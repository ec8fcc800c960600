#pragma once
// `morphplan bench fly` (issue 16): shape-adaptive against max-size and min-size flights over the
// same generated scenes, each flown closed-loop by runFlight (pipeline/flight_loop.h) with the
// same sensor, controller, disturbances and seed; success, true collisions, time to goal, replan
// latency p99 and safe stops per pipeline.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "bench/bench_shard.h"
#include "core/scene_generator.h"
#include "pipeline/flight_loop.h"
#include "sim/disturbances.h"

namespace morphplan {

/** Benchmark options. */
struct FlyBenchOptions {
  /** Scenes flown; scene k is `preset` generated with seed + k, flown with seed + k. */
  int runs = 10;
  std::uint64_t seed = 1;
  /** narrow_gaps or pillars (core/scene_generator.h). */
  std::string preset = "narrow_gaps";
  SceneGeneratorOptions sceneOptions;
  /** Pipeline YAMLs compared (configs/pipelines/). */
  std::vector<std::string> pipelines;
  /** Range sensor YAML (configs/sensors/). */
  std::string sensorPath;
  std::string controller = "geometric";
  DisturbanceSettings disturbances;
  /** Name of the disturbance file ("none" when none), for the tables. */
  std::string disturbanceSource = "none";
  double maxFlightTimeS = 120.0;
  /** The runs this process flies: run k = scene index * pipelines + pipeline index belongs to
   *  shard k mod N + 1. */
  Shard shard;
};

/** One pipeline on one scene. */
struct FlyBenchResult {
  /** Run index k (scene index * pipelines + pipeline index). */
  std::size_t run = 0;
  /** Scene (and flight) seed. */
  std::uint64_t seed = 0;
  /** Pipeline name. */
  std::string pipeline;
  FlightSummary summary;
  /** Wall time of the flight, s (tables only; never in the CSV). */
  double wallSeconds = 0.0;
};

/** Flies every pipeline over every scene of the shard; a progress bar on `progress`. */
std::vector<FlyBenchResult> runFlyBench(const FlyBenchOptions& options, std::ostream& progress);
/** CSV of the results (header included), simulated quantities and latency percentiles. */
std::string flyBenchCsv(const std::vector<FlyBenchResult>& results);
/** Markdown: per pipeline success rate, runs with a true collision, mean time to goal over the
 *  successful runs, worst replan latency p99, safe stops. */
std::string flyBenchMarkdown(const std::vector<FlyBenchResult>& results, const FlyBenchOptions& options);
/** fly.csv and fly.md. */
std::vector<BenchFile> flyBenchOutputs(const std::vector<FlyBenchResult>& results,
                                       const FlyBenchOptions& options);

}  // namespace morphplan
