#pragma once
// `morphplan bench fly`: closed-loop flights (pipeline/flight_loop.h) of several pipelines
// (shape-adaptive vs max-size vs min-size by default) over the same seeded scenes: success,
// true collisions, time to goal, replan latency p99, safe stops per pipeline.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "bench/bench_shard.h"
#include "pipeline/flight_loop.h"

namespace morphplan {

/** Options of `morphplan bench fly`. */
struct FlyBenchOptions {
  int runs = 10;
  std::uint64_t seed = 1;
  /** "narrow_gaps" or "pillars". */
  std::string preset = "narrow_gaps";
  /** Scene length along x, m (the generator's option; 0: the preset's default). */
  double lengthM = 0.0;
  /** Pipeline YAML paths, in table order. */
  std::vector<std::string> pipelines;
  /** Everything else of a flight (sensor, controller, prior, disturbances, limits); its seed
   *  is replaced by the run's. */
  FlightOptions flight;
  /** Progress bar on the given stream (null: none). */
  std::ostream* progress = nullptr;
};

/** One flight. */
struct FlyBenchRun {
  int run = 0;
  std::uint64_t seed = 0;
  std::string pipeline;
  FlightSummary summary;
};

/** Mean and rate figures of one pipeline. */
struct FlyBenchRow {
  std::string pipeline;
  int runs = 0, reached = 0, collisionRuns = 0, totalCollisions = 0;
  /** Mean time to goal over the runs that reached it, s. */
  double meanTimeToGoalS = 0.0;
  /** Mean over the runs every pipeline reached (like-for-like), s; 0 when none. */
  double commonTimeToGoalS = 0.0;
  int commonRuns = 0;
  /** Largest per-run replan latency p99, s (wall). */
  double worstReplanP99S = 0.0;
  double meanSafeStops = 0.0;
};

/** Flies every pipeline on every scene. InputError on bad options. */
std::vector<FlyBenchRun> runFlyBench(const FlyBenchOptions& options);

/** The per-pipeline rows, in the options' pipeline order. */
std::vector<FlyBenchRow> flyBenchRows(const FlyBenchOptions& options, const std::vector<FlyBenchRun>& runs);

/** fly_runs.csv (one row per flight), fly.csv and fly.md (one row per pipeline). */
std::vector<BenchFile> flyBenchOutputs(const FlyBenchOptions& options, const std::vector<FlyBenchRun>& runs);

}  // namespace morphplan
