#pragma once
// `morphplan bench frontends`: every chosen front-end on N seeded generated scenes, each path
// re-checked with the exact FCL checker; results as an OMPL benchmark log (readable by
// ompl_benchmark_statistics.py / Planner Arena), a CSV and a markdown summary.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bench/bench_shard.h"
#include "core/frontend_result.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Options of the benchmark. */
struct FrontendsBenchOptions {
  /** Scenes per front-end; scene i uses seed + i (also the planning seed). */
  int runs = 10;
  std::uint64_t seed = 1;
  /** Front-end types; empty = every registered one. */
  std::vector<std::string> frontends;
  /** Front-end time budget per run, s. */
  double budgetS = 1.0;
  /** Scene preset and its field length, m. */
  std::string preset = "narrow_gaps";
  double length = 40.0;
  RadiusMode mode = RadiusMode::Adaptive;
  /** Draw a progress bar on the progress stream. */
  bool progress = true;
  /** The scenes this process runs: scene i belongs to shard i mod N + 1. */
  Shard shard;
  /** Distance-field cache folder (none: no cache). */
  std::optional<std::string> cacheDir;
};

/** One run. */
struct FrontendsBenchRun {
  std::string frontend;
  /** Scene index i (seed = first seed + i). */
  std::size_t run = 0;
  std::uint64_t seed = 0;
  PlanStatus status = PlanStatus::NoPath;
  double timeS = 0.0, length = 0.0, cost = 0.0;
  double minRadius = 0.0, meanRadius = 0.0;
  std::size_t nodes = 0, waypoints = 0;
  /** Path free of collisions under FCL at <= 2 cm steps and, with velocities, within the limits. */
  bool verified = false;
  bool withinLimits = false;
};

/** All runs plus when and how long. */
struct FrontendsBenchResult {
  std::vector<FrontendsBenchRun> runs;
  std::vector<std::string> frontends;
  double totalTimeS = 0.0;
  std::string startedAt;
  /** Host the runs ran on (of the first shard, after a merge). */
  std::string host;
};

/** Re-checks a waypoint path (Hermite between waypoints with velocities, linear otherwise) with
 *  the exact FCL checker at <= stepM; `withinLimits` reports the dynamic limits where velocities
 *  are known. Returns true when collision-free. */
bool verifyFrontEndPath(const PlanningProblem& problem, const std::vector<Waypoint>& waypoints, double stepM,
                        bool& withinLimits);

/** Runs the benchmark (progress on `progress`). */
FrontendsBenchResult runFrontendsBench(const FrontendsBenchOptions& options, std::ostream& progress);

/** The OMPL benchmark log (see OMPL's "benchmark logfile format"). */
std::string frontendsBenchOmplLog(const FrontendsBenchResult& result, const FrontendsBenchOptions& options);
/** One CSV row per run. */
std::string frontendsBenchCsv(const FrontendsBenchResult& result);
/** Markdown summary per front-end. */
std::string frontendsBenchMarkdown(const FrontendsBenchResult& result, const FrontendsBenchOptions& options);

/** frontends.log, frontends.csv, frontends.md and shard.yaml. */
std::vector<BenchFile> frontendsBenchOutputs(const FrontendsBenchResult& result,
                                             const FrontendsBenchOptions& options);
/** The shard file of the result (options and every run, exact). */
ShardFile frontendsBenchShardFile(const FrontendsBenchResult& result, const FrontendsBenchOptions& options);
/** The outputs of the union of complete, matching shard files (see bench_merge.h). */
std::vector<BenchFile> mergeFrontendsBench(const std::vector<ShardFile>& shards);

}  // namespace morphplan
