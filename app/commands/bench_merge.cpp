// `morphplan bench merge`: the output folders of a bench's shards -> the unsharded tables.
#include "bench/bench_merge.h"

#include <iostream>
#include <memory>

#include "app/command.h"
#include "app/commands/bench_output.h"
#include "bench/bench_plots.h"

namespace morphplan::app {
namespace {

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

int runMerge(const MergeArgs& a) {
  const std::vector<BenchFile> files = mergeBenchOutputs(a.dirs);
  makeOutputDir(a.out);
  writeBenchFiles(a.out, files);
  for (const BenchFile& f : files)
    if (f.name.size() > 3 && f.name.compare(f.name.size() - 3, 3, ".md") == 0) std::cout << f.content;
  writeBenchFigures(a.out, std::cerr);
  return 0;
}

static CommandRegistrar reg(
    {"bench", "merge", "Merge the output folders of a bench's shards into the unsharded tables",
     [](CLI::App& cmd) {
       auto a = std::make_shared<MergeArgs>();
       cmd.add_option("DIR", a->dirs, "Output folders of shards 1..N (each once)")->required();
       cmd.add_option("--out", a->out, "Output directory of the merged tables")->required();
       return std::function<int()>([a] { return runMerge(*a); });
     }});

}  // namespace
}  // namespace morphplan::app
