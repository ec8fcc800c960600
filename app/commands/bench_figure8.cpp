// `morphplan bench figure8`: figure-eight tracking of every controller under the same disturbances.
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/command.h"
#include "app/commands/bench_output.h"
#include "bench/bench_plots.h"
#include "bench/figure8_bench.h"
#include "core/errors.h"

namespace morphplan::app {
namespace {

struct Figure8Args {
  std::string speeds = "1.5,2.0,2.5", disturbances, controllers = "nmpc,nmpc_enhanced,geometric", seed = "1",
              out, shard = "1/1";
  int laps = 3;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) items.push_back(item);
  return items;
}

int runFigure8(const Figure8Args& a) {
  Figure8Options o;
  o.speeds.clear();
  for (const std::string& s : splitList(a.speeds)) {
    try {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used != s.size() || !(v > 0.0) || v > 10.0) throw std::invalid_argument("range");
      o.speeds.push_back(v);
    } catch (const std::exception&) {
      throw InputError("--speeds", "expected comma-separated speeds in (0, 10] m/s, got '" + a.speeds + "'");
    }
  }
  if (o.speeds.empty()) throw InputError("--speeds", "no speed given");
  if (a.laps < 1 || a.laps > 100) throw InputError("--laps", "must be in [1, 100]");
  o.laps = a.laps;
  o.controllers = splitList(a.controllers);
  if (o.controllers.empty()) throw InputError("--controllers", "no controller given");
  if (a.seed.empty() || a.seed.find_first_not_of("0123456789") != std::string::npos || a.seed.size() > 19)
    throw InputError("--seed", "expected a non-negative integer, got '" + a.seed + "'");
  o.seed = std::strtoull(a.seed.c_str(), nullptr, 10);
  if (!a.disturbances.empty()) {
    o.disturbances = loadDisturbances(a.disturbances);
    o.disturbanceSource = a.disturbances;
  }
  o.shard = parseShard(a.shard);
  makeOutputDir(a.out);
  const std::vector<Figure8Result> results = runFigure8Bench(o, std::cerr);
  const std::vector<BenchFile> files = figure8Outputs(results, o);
  writeBenchFiles(a.out, files);
  std::cout << benchFile(files, "figure8.md");
  // The track figures fly every controller once more; a shard draws only what its tables hold.
  if (o.shard.count == 1)
    writeFigure8Figures(o, a.out, std::cerr);
  else
    writeBenchFigures(a.out, std::cerr);
  return 0;
}

static CommandRegistrar reg({"bench", "figure8",
                             "Figure-eight tracking with morphing: every controller, same disturbances",
                             [](CLI::App& cmd) {
                               auto a = std::make_shared<Figure8Args>();
                               cmd.add_option("--speeds", a->speeds, "Peak speeds, m/s (comma-separated)");
                               cmd.add_option("--laps", a->laps, "Laps per run");
                               cmd.add_option("--disturbances", a->disturbances, "Disturbance YAML");
                               cmd.add_option("--controllers", a->controllers,
                                              "Controllers (comma-separated)");
                               cmd.add_option("--seed", a->seed, "Seed for gusts and sensor noise");
                               cmd.add_option("--out", a->out, "Output directory")->required();
                               addShardOption(cmd, a->shard);
                               return std::function<int()>([a] { return runFigure8(*a); });
                             }});

}  // namespace
}  // namespace morphplan::app
