// The shard file of `bench dynamic` and the merge of its shards.
#include "bench/bench_merge.h"
#include "bench/dynamic_bench.h"
#include "core/errors.h"

namespace morphplan {

ShardFile dynamicShardFile(const DynamicBenchOptions& options, const DynamicRuns& runs) {
  ShardFile file;
  file.bench = "dynamic";
  file.shard = options.shard;
  file.runs = options.speeds.size() * static_cast<std::size_t>(options.runs);
  file.options["runs"] = options.runs;
  file.options["seed"] = std::to_string(options.seed);
  file.options["moving_obstacles"] = options.movingObstacles;
  file.options["recheck_step_s"] = exactNumber(options.recheckStepS);
  file.options["speeds"] = YAML::Node(YAML::NodeType::Sequence);
  for (double v : options.speeds) file.options["speeds"].push_back(exactNumber(v));
  for (const std::string& v : runs.variants) file.options["variants"].push_back(v);
  file.records = YAML::Node(YAML::NodeType::Sequence);
  for (const DynamicSceneRun& scene : runs.scenes) {
    YAML::Node s;
    s["run"] = scene.run;
    s["seed"] = std::to_string(scene.seed);
    s["speed_mps"] = exactNumber(scene.speedMps);
    for (const DynamicVariantRun& v : scene.variants) {
      YAML::Node n;
      n["status"] = v.status;
      n["failed_check"] = v.failedCheck;
      n["success"] = v.success ? 1 : 0;
      n["has_trajectory"] = v.hasTrajectory ? 1 : 0;
      n["true_collision"] = v.trueCollision ? 1 : 0;
      n["time_to_goal_s"] = exactNumber(v.timeToGoalS);
      n["planning_time_s"] = exactNumber(v.planningTimeS);
      s["variants"].push_back(n);
    }
    file.records.push_back(s);
  }
  return file;
}

namespace {

DynamicVariantRun readVariant(const YAML::Node& n, const std::string& at) {
  DynamicVariantRun v;
  v.status = readText(n["status"], at + ": status");
  v.failedCheck = n["failed_check"] && !n["failed_check"].IsNull() ? readText(n["failed_check"], at) : "";
  v.success = readCount(n["success"], at + ": success") != 0;
  v.hasTrajectory = readCount(n["has_trajectory"], at + ": has_trajectory") != 0;
  v.trueCollision = readCount(n["true_collision"], at + ": true_collision") != 0;
  v.timeToGoalS = readNumber(n["time_to_goal_s"], at + ": time_to_goal_s");
  v.planningTimeS = readNumber(n["planning_time_s"], at + ": planning_time_s");
  return v;
}

}  // namespace

std::vector<BenchFile> mergeDynamicBench(const std::vector<ShardFile>& shards) {
  const YAML::Node& o = shards.front().options;
  const std::string where = "dynamic shard options";
  DynamicBenchOptions options;
  options.runs = static_cast<int>(readCount(o["runs"], where + ": runs"));
  options.seed = readCount(o["seed"], where + ": seed");
  options.movingObstacles = static_cast<int>(readNumber(o["moving_obstacles"], where + ": moving_obstacles"));
  options.recheckStepS = readNumber(o["recheck_step_s"], where + ": recheck_step_s");
  options.speeds.clear();
  for (const YAML::Node& v : o["speeds"]) options.speeds.push_back(readNumber(v, where + ": speeds"));
  DynamicRuns runs;
  for (const YAML::Node& v : o["variants"]) runs.variants.push_back(readText(v, where + ": variants"));
  for (const YAML::Node& record : recordsInRunOrder(shards)) {
    DynamicSceneRun scene;
    scene.run = readCount(record["run"], "dynamic record: run");
    const std::string at = "dynamic record " + std::to_string(scene.run);
    scene.seed = readCount(record["seed"], at + ": seed");
    scene.speedMps = readNumber(record["speed_mps"], at + ": speed_mps");
    for (const YAML::Node& v : record["variants"]) scene.variants.push_back(readVariant(v, at));
    if (scene.variants.size() != runs.variants.size()) throw InputError(at, "needs one outcome per variant");
    runs.scenes.push_back(std::move(scene));
  }
  return dynamicOutputs(options, runs);
}

}  // namespace morphplan
