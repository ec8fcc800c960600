// `morphplan bench frontends`: every front-end on seeded generated scenes; OMPL benchmark log,
// CSV and markdown summary.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/command.h"
#include "app/commands/bench_output.h"
#include "bench/frontends_bench.h"
#include "collision/field_cache.h"
#include "core/errors.h"

namespace morphplan::app {
namespace {

struct BenchArgs {
  int runs = 10;
  std::uint64_t seed = 1;
  std::string frontends;
  double budget = 1.0;
  std::string preset = "narrow_gaps";
  double length = 40.0;
  std::string mode = "adaptive";
  std::string out;
  std::string shard = "1/1";
  std::optional<std::string> cache;
};

int run(const BenchArgs& args) {
  FrontendsBenchOptions options;
  options.runs = args.runs;
  options.seed = args.seed;
  options.budgetS = args.budget;
  options.preset = args.preset;
  if (!(args.length > 0.0)) throw InputError("--length", "must be positive");
  options.length = args.length;
  options.mode = parseRadiusMode(args.mode, "--mode");
  options.shard = parseShard(args.shard);
  options.cacheDir = resolveCacheDir(args.cache);
  std::stringstream list(args.frontends);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) options.frontends.push_back(item);
  makeOutputDir(args.out);
  const FrontendsBenchResult result = runFrontendsBench(options, std::cerr);
  const std::vector<BenchFile> files = frontendsBenchOutputs(result, options);
  writeBenchFiles(args.out, files);
  std::cout << benchFile(files, "frontends.md");
  return 0;
}

CommandRegistrar reg(
    {"bench", "frontends", "Every front-end on seeded scenes (OMPL benchmark log + CSV + markdown)",
     [](CLI::App& cmd) {
       auto args = std::make_shared<BenchArgs>();
       cmd.add_option("--runs", args->runs, "Scenes (seeds) per front-end")->capture_default_str();
       cmd.add_option("--seed", args->seed, "First scene and planning seed")->capture_default_str();
       cmd.add_option("--frontends", args->frontends, "Comma-separated front-end types (default: all)");
       cmd.add_option("--budget-s", args->budget, "Front-end time budget per run (s)")->capture_default_str();
       cmd.add_option("--preset", args->preset, "Scene preset: narrow_gaps, pillars, grasp_transport")
           ->capture_default_str();
       cmd.add_option("--length", args->length, "Field length of the generated scenes (m)")
           ->capture_default_str();
       cmd.add_option("--mode", args->mode, "Radius mode: adaptive, max_size, min_size")
           ->capture_default_str();
       cmd.add_option("--out", args->out, "Output directory (frontends.log, frontends.csv, frontends.md)")
           ->required();
       addShardOption(cmd, args->shard);
       cmd.add_option("--cache", args->cache, "Distance-field cache folder (default: $MORPHPLAN_CACHE_DIR)");
       return std::function<int()>([args] { return run(*args); });
     }});

}  // namespace
}  // namespace morphplan::app
