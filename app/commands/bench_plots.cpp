// `morphplan bench plots DIR`: the benchmark figures again from DIR's CSV files alone (the
// figures every bench command writes beside its tables; see docs/PYTHON.md, "Figures").
#include "bench/bench_plots.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command.h"
#include "core/errors.h"

namespace morphplan::app {
namespace {

int runBenchPlots(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir, "not a directory");
  std::string why;
  if (plottingPython(why).empty()) throw InputError("figures", why);
  const int rc = runPlots(dir, std::cerr);
  return rc < 0 ? 2 : rc;
}

static CommandRegistrar reg(
    {"bench", "plots", "Draw the benchmark figures (PNG) from a bench output's CSV files", [](CLI::App& cmd) {
       auto dir = std::make_shared<std::string>();
       cmd.add_option("dir", *dir, "Directory with table1.csv, figure8*.csv, collision.csv")->required();
       return std::function<int()>([dir] { return runBenchPlots(*dir); });
     }});

}  // namespace
}  // namespace morphplan::app
