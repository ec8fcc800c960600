// `morphplan bench table1`: the paper's Table I on seeded narrow-gap scenes.
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "app/command.h"
#include "app/commands/bench_output.h"
#include "bench/bench_plots.h"
#include "bench/table1_bench.h"
#include "collision/field_cache.h"
#include "core/errors.h"

namespace morphplan::app {
namespace {

struct Table1Args {
  int runs = 100;
  std::string seed = "1", out, frontend, pipelines, shard = "1/1";
  std::optional<std::string> cache;
};

int runTable1Command(const Table1Args& a) {
  Table1Options o;
  if (a.runs < 1 || a.runs > 100000) throw InputError("--runs", "must be in [1, 100000]");
  o.runs = a.runs;
  if (a.seed.empty() || a.seed.size() > 20 || a.seed.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("--seed", "expected a non-negative integer, got '" + a.seed + "'");
  errno = 0;
  o.seed = std::strtoull(a.seed.c_str(), nullptr, 10);
  if (errno == ERANGE) throw InputError("--seed", "out of range");
  o.shard = parseShard(a.shard);
  o.pipelineDir = a.pipelines.empty() ? defaultPipelineDir() : a.pipelines;
  if (!a.frontend.empty()) o.frontend = a.frontend;
  o.progress = &std::cerr;
  o.cacheDir = resolveCacheDir(a.cache);
  makeOutputDir(a.out);
  const Table1Runs runs = runTable1Scenes(o);
  writeBenchFiles(a.out, table1Outputs(o, runs));
  std::cout << table1Markdown(table1Rows(runs), o);
  writeBenchFigures(a.out, std::cerr);
  return 0;
}

static CommandRegistrar reg(
    {"bench", "table1", "Table I: adaptive vs max-size vs min-size on narrow-gap scenes", [](CLI::App& cmd) {
       auto a = std::make_shared<Table1Args>();
       cmd.add_option("--runs", a->runs, "Number of seeded scenes (default 100)");
       cmd.add_option("--seed", a->seed, "First scene seed (default 1)");
       cmd.add_option("--out", a->out, "Output directory")->required();
       cmd.add_option("--frontend", a->frontend, "Front-end type for all modes");
       cmd.add_option("--pipelines", a->pipelines,
                      "Directory with shape_adaptive.yaml, max_size.yaml, min_size.yaml");
       addShardOption(cmd, a->shard);
       cmd.add_option("--cache", a->cache, "Distance-field cache folder (default: $MORPHPLAN_CACHE_DIR)");
       return std::function<int()>([a] { return runTable1Command(*a); });
     }});

}  // namespace
}  // namespace morphplan::app
