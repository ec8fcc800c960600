// The figure-eight benchmark's shard file and the merge of its shards.
#include "bench/bench_merge.h"
#include "bench/figure8_bench.h"
#include "core/errors.h"

namespace morphplan {

ShardFile figure8ShardFile(const std::vector<Figure8Result>& results, const Figure8Options& options) {
  ShardFile file;
  file.bench = "figure8";
  file.shard = options.shard;
  file.runs = options.speeds.size() * options.controllers.size();
  for (const double v : options.speeds) file.options["speeds"].push_back(exactNumber(v));
  for (const std::string& c : options.controllers) file.options["controllers"].push_back(c);
  file.options["laps"] = options.laps;
  file.options["amplitude_m"] = exactNumber(options.amplitude);
  file.options["disturbances"] = options.disturbanceSource;
  file.options["seed"] = std::to_string(options.seed);
  file.records = YAML::Node(YAML::NodeType::Sequence);
  for (const Figure8Result& r : results) {
    YAML::Node n;
    n["run"] = r.run;
    n["controller"] = r.controller;
    n["speed_mps"] = exactNumber(r.speed);
    n["rmse_m"] = exactNumber(r.rmse);
    n["max_error_m"] = exactNumber(r.maxError);
    n["diverged"] = r.diverged ? 1 : 0;
    n["simulated_s"] = exactNumber(r.simulatedSeconds);
    n["wall_s"] = exactNumber(r.wallSeconds);
    file.records.push_back(n);
  }
  return file;
}

std::vector<BenchFile> mergeFigure8Bench(const std::vector<ShardFile>& shards) {
  const YAML::Node& o = shards.front().options;
  const std::string where = "figure8 shard options";
  Figure8Options options;
  options.speeds.clear();
  for (const YAML::Node& v : o["speeds"]) options.speeds.push_back(readNumber(v, where + ": speeds"));
  options.controllers.clear();
  for (const YAML::Node& c : o["controllers"])
    options.controllers.push_back(readText(c, where + ": controllers"));
  options.laps = static_cast<int>(readCount(o["laps"], where + ": laps"));
  options.amplitude = readNumber(o["amplitude_m"], where + ": amplitude_m");
  options.disturbanceSource = readText(o["disturbances"], where + ": disturbances");
  options.seed = readCount(o["seed"], where + ": seed");
  std::vector<Figure8Result> results;
  for (const YAML::Node& n : recordsInRunOrder(shards)) {
    Figure8Result r;
    r.run = readCount(n["run"], "figure8 record: run");
    const std::string at = "figure8 record " + std::to_string(r.run);
    r.controller = readText(n["controller"], at + ": controller");
    r.speed = readNumber(n["speed_mps"], at + ": speed_mps");
    r.rmse = readNumber(n["rmse_m"], at + ": rmse_m");
    r.maxError = readNumber(n["max_error_m"], at + ": max_error_m");
    r.diverged = readCount(n["diverged"], at + ": diverged") != 0;
    r.simulatedSeconds = readNumber(n["simulated_s"], at + ": simulated_s");
    r.wallSeconds = readNumber(n["wall_s"], at + ": wall_s");
    results.push_back(r);
  }
  return figure8Outputs(results, options);
}

}  // namespace morphplan
