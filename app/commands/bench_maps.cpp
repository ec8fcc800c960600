// `morphplan bench maps`: seeded free start/goal pairs on one map, classified by the connectivity
// check and planned by each pipeline; maps.csv + maps.md.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/command.h"
#include "app/commands/bench_output.h"
#include "bench/maps_bench.h"
#include "core/errors.h"

namespace morphplan::app {
namespace {

struct BenchArgs {
  std::string map;
  int pairs = 20;
  std::uint64_t seed = 1;
  double minDistance = 2.0;
  std::optional<double> clearance;
  std::string pipelines;
  std::string cache;
  std::string out;
  std::string shard = "1/1";
};

int run(const BenchArgs& args) {
  MapsBenchOptions options;
  options.map = args.map;
  options.pairs = args.pairs;
  options.seed = args.seed;
  options.minDistanceM = args.minDistance;
  options.clearanceM = args.clearance;
  if (!args.cache.empty()) options.cacheDir = args.cache;
  options.shard = parseShard(args.shard);
  std::stringstream list(args.pipelines);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) options.pipelines.push_back(item);
  if (!args.pipelines.empty() && options.pipelines.empty())
    throw InputError("--pipelines", "expected a comma-separated list of pipelines");
  makeOutputDir(args.out);
  MapsBenchResult result = runMapsBench(options, std::cerr);
  // maps.csv first, timed, so the markdown can say what writing cost.
  const auto w0 = std::chrono::steady_clock::now();
  writeFileAtomically((std::filesystem::path(args.out) / "maps.csv").string(), mapsBenchCsv(result));
  result.writeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const std::vector<BenchFile> files = mapsBenchOutputs(result, options);
  writeBenchFiles(args.out, files);
  std::cout << benchFile(files, "maps.md");
  return 0;
}

CommandRegistrar reg(
    {"bench", "maps", "Seeded free start/goal pairs on one map, planned by each pipeline (CSV + markdown)",
     [](CLI::App& cmd) {
       auto args = std::make_shared<BenchArgs>();
       cmd.add_option("--map", args->map, "Scene YAML or .bt/.ot map")->required();
       cmd.add_option("--pairs", args->pairs, "Start/goal pairs")->capture_default_str();
       cmd.add_option("--seed", args->seed, "Seed of the pairs (and, + pair index, of the planners)")
           ->capture_default_str();
       cmd.add_option("--min-distance", args->minDistance, "Least start-goal distance (m)")
           ->capture_default_str();
       cmd.add_option("--clearance", args->clearance,
                      "Least clearance of start and goal (m; default r_max + the first pipeline's margin)");
       cmd.add_option("--pipelines", args->pipelines,
                      "Comma-separated pipeline files or names of configs/pipelines (default: "
                      "shape_adaptive,max_size,min_size)");
       cmd.add_option("--cache", args->cache, "Distance-field cache folder");
       cmd.add_option("--out", args->out, "Output directory (maps.csv, maps.md, shard.yaml)")->required();
       addShardOption(cmd, args->shard);
       return std::function<int()>([args] { return run(*args); });
     }});

}  // namespace
}  // namespace morphplan::app
