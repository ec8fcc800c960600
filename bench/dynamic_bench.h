#pragma once
// `morphplan bench dynamic` (issue 17): seeded `crossing` scenes at each obstacle speed, planned
// with each pipeline (known motion) and with the ignore-motion baseline; success, true
// collisions (an FCL re-check of every trajectory against the moving shapes at fine time steps,
// independent of the verifier's sweep), time to goal and planning time per pipeline and speed.
// Sensed motion (flights) is bench/dynamic_sensed.h.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_shard.h"
#include "core/trajectory.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Options of `morphplan bench dynamic`. */
struct DynamicBenchOptions {
  /** Scenes per speed (seeds seed .. seed + runs - 1, the same scenes at every speed). */
  int runs = 20;
  std::uint64_t seed = 1;
  /** Obstacle speeds, m/s. */
  std::vector<double> speeds{0.0, 0.5, 1.0, 1.5};
  /** Pipeline YAML paths or names of configs/pipelines; empty = shape_adaptive, max_size,
   *  min_size. The first also runs as the ignore-motion baseline. */
  std::vector<std::string> pipelines;
  /** Moving obstacles per scene (-1: the crossing preset's default). */
  int movingObstacles = -1;
  /** Time step of the independent re-check, s. */
  double recheckStepS = 1e-3;
  /** Progress bar on the given stream (null: none). */
  std::ostream* progress = nullptr;
  /** Run k = speed index x runs + scene index belongs to shard k mod N + 1. */
  Shard shard;
  /** Distance-field cache folder (none: no cache). */
  std::optional<std::string> cacheDir;
};

/** One variant (a pipeline, or the baseline) on one scene. */
struct DynamicVariantRun {
  std::string status;
  /** The failed verification check when the status is verification_failed. */
  std::string failedCheck;
  bool success = false;
  /** The optimizer produced a trajectory (verified or not). */
  bool hasTrajectory = false;
  /** The independent re-check found a contact on that trajectory. */
  bool trueCollision = false;
  /** Trajectory duration (time to goal) and front-end + optimizer + verification wall time, s. */
  double timeToGoalS = 0.0, planningTimeS = 0.0;
};

/** One scene at one speed: run index, seed, speed and every variant's outcome. */
struct DynamicSceneRun {
  std::size_t run = 0;
  std::uint64_t seed = 0;
  double speedMps = 0.0;
  std::vector<DynamicVariantRun> variants;
};

/** What (a shard of) the bench ran, with the variants' names (the pipelines', then
 *  `<first>+ignore_motion`). */
struct DynamicRuns {
  std::vector<std::string> variants;
  std::vector<DynamicSceneRun> scenes;
};

/** One variant at one speed. */
struct DynamicRow {
  std::string variant;
  double speedMps = 0.0;
  int runs = 0, successes = 0;
  /** Successes the re-check finds in contact (must be 0), and all produced trajectories that
   *  are (the baseline's teeth). */
  int collidingSuccesses = 0, trajectories = 0, collidingTrajectories = 0;
  /** Runs refused by the verifier's moving_obstacles check, and dynamic_unsupported runs. */
  int movingRefusals = 0, unsupported = 0;
  /** Means over the successes (time to goal) and over all runs (planning time), s. */
  double timeToGoalS = 0.0, planningTimeS = 0.0;
};

/** The independent re-check: the body (and payload) of `problem` along `trajectory` every
 *  `stepS` (and at the end) against the static map (FCL) and the moving shapes at scene time
 *  problem.startTimeS + t; true at the first contact. */
bool recheckCollides(const PlanningProblem& problem, const PiecewiseTrajectory& trajectory, double stepS,
                     double yaw = 0.0);

/** Runs the scenes of options.shard. InputError on bad options. */
DynamicRuns runDynamicBench(const DynamicBenchOptions& options);

/** Rows per speed and variant, in speed then variant order. */
std::vector<DynamicRow> dynamicRows(const DynamicRuns& runs);

/** The markdown table (known motion; the sensed flights are dynamic_sensed.md). */
std::string dynamicMarkdown(const std::vector<DynamicRow>& rows, const DynamicBenchOptions& options);

/** dynamic_runs.csv, dynamic.csv, dynamic.md and shard.yaml. */
std::vector<BenchFile> dynamicOutputs(const DynamicBenchOptions& options, const DynamicRuns& runs);

/** The shard file of the runs (options and every outcome, exact). */
ShardFile dynamicShardFile(const DynamicBenchOptions& options, const DynamicRuns& runs);

/** The outputs of the union of complete, matching shard files (see bench_merge.h). */
std::vector<BenchFile> mergeDynamicBench(const std::vector<ShardFile>& shards);

}  // namespace morphplan
