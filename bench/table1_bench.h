#pragma once
// Table I of the paper: N seeded narrow-gap scenes, each planned in the three radius modes
// (shape-adaptive, Max-Size, Min-Size) with the same front-end and optimizer settings; mean
// PCE, RCE, SORR, time cost, total cost, energy, success rate and planning time per mode.
#include <cstdint>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_shard.h"

namespace morphplan {

/** Options of `morphplan bench table1`. */
struct Table1Options {
  int runs = 100;
  std::uint64_t seed = 1;
  /** Directory holding shape_adaptive.yaml, max_size.yaml, min_size.yaml. */
  std::string pipelineDir;
  /** Front-end override for all three modes. */
  std::optional<std::string> frontend;
  /** Progress bar on the given stream (null: none). */
  std::ostream* progress = nullptr;
  /** The scenes this process runs: scene k belongs to shard k mod N + 1. */
  Shard shard;
  /** Distance-field cache folder (none: no cache). */
  std::optional<std::string> cacheDir;
};

/** One mode's outcome on one scene (what the tables are computed from). */
struct Table1ModeRun {
  std::string status;
  bool success = false;
  /** Front-end + optimizer + verification wall time, s. */
  double planningTimeS = 0.0;
  /** The plan record's metrics. */
  std::map<std::string, double> metrics;
};

/** One scene: index k, seed (first seed + k) and the three modes' outcomes. */
struct Table1SceneRun {
  std::size_t run = 0;
  std::uint64_t seed = 0;
  std::vector<Table1ModeRun> modes;
};

/** The scenes a (shard of the) benchmark ran, in scene order, with the modes' names. */
struct Table1Runs {
  std::vector<std::string> modes;
  std::vector<Table1SceneRun> scenes;
};

/** Means of one mode. */
struct Table1Row {
  std::string mode;
  int runs = 0, successes = 0;
  /** Means over the scenes where every mode succeeded (a like-for-like comparison). */
  int commonRuns = 0;
  double pce = 0, rce = 0, sorr = 0, timeCost = 0, totalCost = 0, energyKj = 0, planningTimeS = 0;
  /** Mean planning time over all runs of the mode, s. */
  double planningTimeAllS = 0;
};

/** Runs the scenes of `options.shard`. InputError on bad options. */
Table1Runs runTable1Scenes(const Table1Options& options);

/** The rows (adaptive, max_size, min_size) of the scenes, summed in scene order. */
std::vector<Table1Row> table1Rows(const Table1Runs& runs);

/** table1_runs.csv, table1.csv, table1.md and shard.yaml of the scenes. */
std::vector<BenchFile> table1Outputs(const Table1Options& options, const Table1Runs& runs);

/** The shard file of the scenes (options, every mode's outcome, exact). */
ShardFile table1ShardFile(const Table1Options& options, const Table1Runs& runs);

/** The outputs of the union of complete, matching shard files (see bench_merge.h). */
std::vector<BenchFile> mergeTable1(const std::vector<ShardFile>& shards);

/** configs/pipelines of the source tree when present, else of the install tree. */
std::string defaultPipelineDir();

/** A `--pipelines` item as a file: the item itself when it is a file, else the shipped
 *  pipeline of that name in defaultPipelineDir(); InputError naming `--pipelines` otherwise. */
std::string pipelineItemPath(const std::string& item);

/** The markdown table of the rows. */
std::string table1Markdown(const std::vector<Table1Row>& rows, const Table1Options& options);

}  // namespace morphplan
