#pragma once
// `morphplan bench collision`: how well the sampled-point clearance model (distance field at
// N_theta x (N_l + 1) surface points) agrees with the exact FCL check, and what each costs,
// on random states near obstacles.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_shard.h"
#include "core/payload.h"
#include "core/scene.h"

namespace morphplan {

/** Options of the collision benchmark. */
struct CollisionBenchOptions {
  /** Scene file; empty = a generated narrow_gaps scene (seed `seed`). */
  std::string scenePath;
  /** Payload in the body model, if any. */
  std::optional<Payload> payload;
  /** Angular resolutions N_theta to compare. */
  std::vector<int> nTheta{8, 16, 32};
  /** Axial resolutions N_l to compare. */
  std::vector<int> nL{1, 2, 4};
  /** Number of random states. */
  int samples = 2000;
  /** Seed of the state sampler (and of the generated scene). */
  std::uint64_t seed = 1;
  /** D_margin for the "< margin" columns, m. */
  double margin = 0.05;
  /** States are drawn with the body origin within this distance of an obstacle surface plus
   *  the body's bounding radius, m. */
  double nearDistance = 0.3;
  /** Largest tilt (roll and pitch), rad. */
  double maxTilt = 0.26;
  /** Robot radius range, m. */
  double rMin = 0.131, rMax = 0.211;
  /** Cylinder height, m. */
  double height = 0.10;
  /** The states this process evaluates: state k (in draw order) belongs to shard k mod N + 1;
   *  every shard draws the same states. */
  Shard shard;
};

/** One resolution's figures. */
struct CollisionBenchRow {
  int nTheta = 0, nL = 0;
  /** Sample points per query (cylinder + payload). */
  std::size_t points = 0;
  /** States evaluated and how many FCL calls a collision. */
  std::size_t states = 0, fclCollisions = 0;
  /** FCL collides but clearance >= 0 / >= margin. */
  std::size_t missed = 0, missedAtMargin = 0;
  /** FCL free but clearance < 0 / < margin. */
  std::size_t falseAlarms = 0, falseAlarmsAtMargin = 0;
  /** Largest clearance the model gave a state that FCL finds in collision, m (0 if none). */
  double worstMissedClearance = 0.0;
  /** Mean CPU time of one ShapeClearance::evaluate (with gradients), ns. */
  double clearanceNs = 0.0;
  /** Mean CPU time of one FclCollisionChecker::inCollision, ns. */
  double fclNs = 0.0;
};

/** Whole result with the context needed to report it. */
struct CollisionBenchResult {
  std::string sceneName;
  double resolution = 0.0;
  double fieldBuildS = 0.0;
  std::vector<CollisionBenchRow> rows;
};

/** Runs the benchmark; progress lines on `progress`. InputError on bad options. */
CollisionBenchResult runCollisionBench(const CollisionBenchOptions& options, std::ostream& progress);

/** CSV text (header + one line per row). */
std::string collisionBenchCsv(const CollisionBenchResult& result);
/** Markdown table with the options used. */
std::string collisionBenchMarkdown(const CollisionBenchResult& result, const CollisionBenchOptions& options);

/** collision.csv, collision.md and shard.yaml. */
std::vector<BenchFile> collisionBenchOutputs(const CollisionBenchResult& result,
                                             const CollisionBenchOptions& options);
/** The shard file of the result (options and every row's counts, exact). */
ShardFile collisionBenchShardFile(const CollisionBenchResult& result, const CollisionBenchOptions& options);
/** The outputs of the union of complete, matching shard files: counts summed, the worst missed
 *  clearance the largest, CPU times per query the state-weighted means, the field build time the
 *  longest (see bench_merge.h). */
std::vector<BenchFile> mergeCollisionBench(const std::vector<ShardFile>& shards);

}  // namespace morphplan
