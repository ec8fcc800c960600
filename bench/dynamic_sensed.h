#pragma once
// The sensed variant of `morphplan bench dynamic` (issue 17 item 4): each crossing scene flown
// by `fly` (pipeline/flight_loop.h) on the full prior of its STATIC map with the depth camera,
// the moving obstacles sensed, tracked and predicted (pipeline/sensed_obstacles.h). Success,
// true collisions (the truth monitor: every sim step against the true moving shapes), time to
// goal, replan latency and the prediction errors per pipeline and speed: dynamic_sensed_runs.csv
// and dynamic_sensed.md. Flights are not sharded (the plan rows are).
#include <string>
#include <vector>

#include "bench/bench_shard.h"
#include "bench/dynamic_bench.h"
#include "pipeline/flight_loop.h"

namespace morphplan {

/** Options of the sensed variant on top of the bench's (runs, seed, speeds, pipelines). */
struct DynamicSensedOptions {
  /** Range sensor YAML; controller; simulated time limit per flight, s. */
  std::string sensorPath, controller = "geometric";
  double maxFlightTimeS = 60.0;
  /** Moving-obstacle settings of every flight. */
  SensedObstacleOptions moving;
};

/** One flight. */
struct DynamicSensedRun {
  std::uint64_t seed = 0;
  double speedMps = 0.0;
  std::string pipeline;
  FlightSummary summary;
};

/** Flies every scene (seed x speed) with every pipeline of `bench` (sensed motion). */
std::vector<DynamicSensedRun> runDynamicSensed(const DynamicBenchOptions& bench,
                                               const DynamicSensedOptions& o);

/** dynamic_sensed_runs.csv (one row per flight) and dynamic_sensed.md (per pipeline and speed:
 *  reached, true collisions, mean time to goal over the reached, replan latency p50 / worst p99,
 *  prediction error mean / p95 / max over all scored predictions, wrong fraction). */
std::vector<BenchFile> dynamicSensedOutputs(const DynamicSensedOptions& o,
                                            const std::vector<DynamicSensedRun>& runs);

}  // namespace morphplan
