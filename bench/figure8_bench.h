#pragma once
// `morphplan bench figure8`: every controller tracks a figure-eight at several peak speeds while
// the radius morphs between r_min and r_max, under the same disturbances; RMSE and maximum
// position error per controller and speed, and the reduction of nmpc_enhanced against nmpc.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "bench/bench_shard.h"
#include "core/trajectory.h"
#include "sim/disturbances.h"

namespace morphplan {

/** Figure-eight geometry: x = A sin(w t), y = (A / 2) sin(2 w t), z = height, with the peak speed
 *  sqrt(2) A w; r = (r_min + r_max) / 2 + (r_max - r_min) / 2 cos(2 w t). Fitted as C^2 quintic
 *  Hermite pieces (position, velocity, acceleration matched at every knot). */
PiecewiseTrajectory makeFigureEight(double peakSpeed, int laps, double rMin, double rMax,
                                    double amplitude = 1.5, double height = 1.0, int piecesPerLap = 32);

/** Benchmark options. */
struct Figure8Options {
  std::vector<double> speeds{1.5, 2.0, 2.5};
  int laps = 3;
  double amplitude = 1.5;
  std::vector<std::string> controllers{"nmpc", "nmpc_enhanced", "geometric"};
  DisturbanceSettings disturbances;
  std::string disturbanceSource = "none";
  std::uint64_t seed = 1;
  /** The runs this process flies: run k = speed index * controllers + controller index belongs to
   *  shard k mod N + 1. */
  Shard shard;
};

/** One controller at one speed. */
struct Figure8Result {
  /** Run index k (speed index * controllers + controller index). */
  std::size_t run = 0;
  std::string controller;
  double speed = 0.0;
  double rmse = 0.0, maxError = 0.0;
  bool diverged = false;
  double simulatedSeconds = 0.0, wallSeconds = 0.0;
};

/** Runs every controller at every speed of the shard (progress lines on `progress`). */
std::vector<Figure8Result> runFigure8Bench(const Figure8Options& options, std::ostream& progress);
/** CSV of the results (header included). */
std::string figure8Csv(const std::vector<Figure8Result>& results);
/** Markdown table with the reduction of nmpc_enhanced against nmpc per speed. */
std::string figure8Markdown(const std::vector<Figure8Result>& results, const Figure8Options& options);

/** figure8.csv, figure8.md and shard.yaml. */
std::vector<BenchFile> figure8Outputs(const std::vector<Figure8Result>& results,
                                      const Figure8Options& options);
/** The shard file of the results (options and every run, exact). */
ShardFile figure8ShardFile(const std::vector<Figure8Result>& results, const Figure8Options& options);
/** The outputs of the union of complete, matching shard files (see bench_merge.h). */
std::vector<BenchFile> mergeFigure8Bench(const std::vector<ShardFile>& shards);

}  // namespace morphplan
