// Table I's shard file and the merge of its shards.
#include "bench/bench_merge.h"
#include "bench/table1_bench.h"
#include "core/errors.h"

namespace morphplan {

ShardFile table1ShardFile(const Table1Options& options, const Table1Runs& runs) {
  ShardFile file;
  file.bench = "table1";
  file.shard = options.shard;
  file.runs = static_cast<std::size_t>(options.runs);
  file.options["runs"] = options.runs;
  file.options["seed"] = std::to_string(options.seed);
  file.options["frontend"] = options.frontend.value_or("");
  for (const std::string& m : runs.modes) file.options["modes"].push_back(m);
  file.records = YAML::Node(YAML::NodeType::Sequence);
  for (const Table1SceneRun& scene : runs.scenes) {
    YAML::Node s;
    s["run"] = scene.run;
    s["seed"] = std::to_string(scene.seed);
    for (const Table1ModeRun& m : scene.modes) {
      YAML::Node mode;
      mode["status"] = m.status;
      mode["success"] = m.success ? 1 : 0;
      mode["planning_time_s"] = exactNumber(m.planningTimeS);
      mode["metrics"] = YAML::Node(YAML::NodeType::Map);
      for (const auto& [key, value] : m.metrics) mode["metrics"][key] = exactNumber(value);
      s["modes"].push_back(mode);
    }
    file.records.push_back(s);
  }
  return file;
}

std::vector<BenchFile> mergeTable1(const std::vector<ShardFile>& shards) {
  const YAML::Node& o = shards.front().options;
  const std::string where = "table1 shard options";
  Table1Options options;
  options.runs = static_cast<int>(readCount(o["runs"], where + ": runs"));
  options.seed = readCount(o["seed"], where + ": seed");
  const std::string frontend = readText(o["frontend"], where + ": frontend");
  if (!frontend.empty()) options.frontend = frontend;
  Table1Runs runs;
  for (const YAML::Node& m : o["modes"]) runs.modes.push_back(readText(m, where + ": modes"));
  for (const YAML::Node& record : recordsInRunOrder(shards)) {
    Table1SceneRun scene;
    scene.run = readCount(record["run"], "table1 record: run");
    const std::string at = "table1 record " + std::to_string(scene.run);
    scene.seed = readCount(record["seed"], at + ": seed");
    for (const YAML::Node& m : record["modes"]) {
      Table1ModeRun mode;
      mode.status = readText(m["status"], at + ": status");
      mode.success = readCount(m["success"], at + ": success") != 0;
      mode.planningTimeS = readNumber(m["planning_time_s"], at + ": planning_time_s");
      for (const auto& kv : m["metrics"])
        mode.metrics[kv.first.Scalar()] = readNumber(kv.second, at + ": metrics");
      scene.modes.push_back(std::move(mode));
    }
    if (scene.modes.size() != runs.modes.size()) throw InputError(at, "needs one outcome per mode");
    runs.scenes.push_back(std::move(scene));
  }
  return table1Outputs(options, runs);
}

}  // namespace morphplan
