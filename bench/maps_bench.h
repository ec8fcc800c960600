#pragma once
// `morphplan bench maps`: seeded free start/goal pairs on one map, each classified by the
// connectivity check and planned by every chosen pipeline, with the collision models built once
// per pipeline and reused across the pairs; a CSV row per pair x pipeline (status, stage timings,
// path length, minimum radius) and a markdown summary per pipeline.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bench/bench_shard.h"
#include "core/plan_record.h"

namespace morphplan {

/** Options of the benchmark. */
struct MapsBenchOptions {
  /** Scene YAML or .bt/.ot map. */
  std::string map;
  /** Start/goal pairs; pair i is drawn from its own generator seeded with (seed, i). */
  int pairs = 20;
  std::uint64_t seed = 1;
  /** Least straight-line distance between start and goal, m. */
  double minDistanceM = 2.0;
  /** Least field clearance of start and goal, m; default r_max + the first pipeline's margin. */
  std::optional<double> clearanceM;
  /** Pipeline YAML paths or names of configs/pipelines; empty = shape_adaptive, max_size, min_size. */
  std::vector<std::string> pipelines;
  /** Distance-field cache folder (QueryOverrides::cacheDir), if any. */
  std::optional<std::string> cacheDir;
  /** Draw a progress bar on the progress stream. */
  bool progress = true;
  /** The pairs this process plans: pair i belongs to shard i mod N + 1. */
  Shard shard;
};

/** One sampled pair and its connectivity verdict. */
struct MapsBenchPair {
  MapsBenchPair() = default;
  /** Pair `pairId` from `from` to `to`, not classified yet. */
  MapsBenchPair(std::size_t pairId, const Eigen::Vector3d& from, const Eigen::Vector3d& to)
      : id(pairId), start(from), goal(to) {}
  std::size_t id = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), goal = Eigen::Vector3d::Zero();
  /** Verdict of checkReachability: reachable, start_enclosed, goal_enclosed. */
  std::string verdict;
  bool reachable = false;
  /** Wall time of the connectivity check, s. */
  double reachTimeS = 0.0;
  /** |goal - start|, m. */
  double distance() const { return (goal - start).norm(); }
};

/** One plan: a pair with a pipeline. */
struct MapsBenchRow {
  std::size_t pair = 0;
  /** Pipeline name (its YAML's `name`). */
  std::string pipeline;
  PlanStatus status = PlanStatus::NoPath;
  std::string message;
  /** read/octree: the map's load; field/fcl_tree: the pipeline's collision models (built once,
   *  the same on each of its rows); frontend/optimizer/verification: this plan; write 0; total:
   *  this plan's run (the pipeline's wall time). */
  StageTimings timings;
  /** Arc length of the trajectory in x, y, z, m; NaN unless verified. */
  double pathLengthM = 0.0;
  /** Smallest radius along the trajectory, m; NaN unless verified. */
  double minRadiusM = 0.0;
  int attempts = 0;
  /** The bench's own exact FCL re-check of the whole trajectory at <= 1 cm steps found no
   *  contact (false when there is no trajectory). */
  bool recheckFree = false;
};

/** All rows plus context. */
struct MapsBenchResult {
  std::string mapName;
  /** This shard's pairs (all of them unsharded), in id order. */
  std::vector<MapsBenchPair> pairs;
  /** Pipeline names in run order. */
  std::vector<std::string> pipelines;
  /** Pair-major: pair 0 with every pipeline, then pair 1, ... (this shard's pairs only). */
  std::vector<MapsBenchRow> rows;
  /** Clearance and distance the pairs were drawn with, m. */
  double clearanceM = 0.0, minDistanceM = 0.0;
  /** Draws spent finding the pairs. */
  std::size_t draws = 0;
  /** Wall time of writing maps.csv, s: filled by the caller before it makes the markdown. */
  double writeS = 0.0;
  double totalTimeS = 0.0;
  std::string startedAt, host;
};

/** Samples the pairs, classifies and plans them (progress on `progress`). InputError (exit 2)
 *  naming the option for bad options, and naming --map when fewer than `pairs` pairs can be
 *  found within the draw limit (200 draws per pair plus 10 000). */
MapsBenchResult runMapsBench(const MapsBenchOptions& options, std::ostream& progress);

/** One CSV row per pair x pipeline. Wall-clock columns end in `_time_s`. */
std::string mapsBenchCsv(const MapsBenchResult& result);
/** Markdown summary per pipeline. */
std::string mapsBenchMarkdown(const MapsBenchResult& result, const MapsBenchOptions& options);
/** maps.csv, maps.md and shard.yaml (the markdown with result.writeS as it stands). */
std::vector<BenchFile> mapsBenchOutputs(const MapsBenchResult& result, const MapsBenchOptions& options);
/** The shard file of the result (options, context and every pair's rows, exact). */
ShardFile mapsBenchShardFile(const MapsBenchResult& result, const MapsBenchOptions& options);
/** The outputs of the union of complete, matching shard files (see bench_merge.h). */
std::vector<BenchFile> mergeMapsBench(const std::vector<ShardFile>& shards);

}  // namespace morphplan
