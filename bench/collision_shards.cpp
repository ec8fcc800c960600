// The collision-model benchmark's shard file and the merge of its shards.
#include <algorithm>

#include "bench/bench_merge.h"
#include "bench/collision_bench.h"
#include "core/errors.h"

namespace morphplan {
namespace {

YAML::Node rowNode(const CollisionBenchRow& r) {
  YAML::Node n;
  n["n_theta"] = r.nTheta;
  n["n_l"] = r.nL;
  n["points"] = r.points;
  n["states"] = r.states;
  n["fcl_collisions"] = r.fclCollisions;
  n["missed"] = r.missed;
  n["missed_at_margin"] = r.missedAtMargin;
  n["false_alarms"] = r.falseAlarms;
  n["false_alarms_at_margin"] = r.falseAlarmsAtMargin;
  n["worst_missed_clearance_m"] = exactNumber(r.worstMissedClearance);
  n["clearance_cpu_ns"] = exactNumber(r.clearanceNs);
  n["fcl_cpu_ns"] = exactNumber(r.fclNs);
  return n;
}

// Adds one shard's row to the merged row (the first shard's row starts it).
void addRow(CollisionBenchRow& into, const YAML::Node& n, const std::string& at) {
  const int nTheta = static_cast<int>(readCount(n["n_theta"], at + ": n_theta"));
  const int nL = static_cast<int>(readCount(n["n_l"], at + ": n_l"));
  if (into.states > 0 && (nTheta != into.nTheta || nL != into.nL))
    throw InputError(at, "rows are not those of the other shards");
  into.nTheta = nTheta;
  into.nL = nL;
  into.points = readCount(n["points"], at + ": points");
  const std::size_t states = readCount(n["states"], at + ": states");
  const double w0 = static_cast<double>(into.states), w1 = static_cast<double>(states);
  const double total = std::max(1.0, w0 + w1);
  into.clearanceNs =
      (w0 * into.clearanceNs + w1 * readNumber(n["clearance_cpu_ns"], at + ": clearance_cpu_ns")) / total;
  into.fclNs = (w0 * into.fclNs + w1 * readNumber(n["fcl_cpu_ns"], at + ": fcl_cpu_ns")) / total;
  into.states += states;
  into.fclCollisions += readCount(n["fcl_collisions"], at + ": fcl_collisions");
  into.missed += readCount(n["missed"], at + ": missed");
  into.missedAtMargin += readCount(n["missed_at_margin"], at + ": missed_at_margin");
  into.falseAlarms += readCount(n["false_alarms"], at + ": false_alarms");
  into.falseAlarmsAtMargin += readCount(n["false_alarms_at_margin"], at + ": false_alarms_at_margin");
  into.worstMissedClearance =
      std::max(into.worstMissedClearance,
               readNumber(n["worst_missed_clearance_m"], at + ": worst_missed_clearance_m"));
}

}  // namespace

ShardFile collisionBenchShardFile(const CollisionBenchResult& result, const CollisionBenchOptions& options) {
  ShardFile file;
  file.bench = "collision";
  file.shard = options.shard;
  file.runs = static_cast<std::size_t>(options.samples);
  YAML::Node& o = file.options;
  o["scene"] = options.scenePath;
  o["payload"] =
      options.payload ? (options.payload->shape == Payload::Shape::Box ? "box" : "cylinder") : "none";
  if (options.payload)
    for (int i = 0; i < 3; ++i) {
      o["payload_size_m"].push_back(exactNumber(options.payload->size[i]));
      o["payload_offset_m"].push_back(exactNumber(options.payload->offset[i]));
    }
  for (const int n : options.nTheta) o["n_theta"].push_back(n);
  for (const int n : options.nL) o["n_l"].push_back(n);
  o["samples"] = options.samples;
  o["seed"] = std::to_string(options.seed);
  o["margin_m"] = exactNumber(options.margin);
  o["near_distance_m"] = exactNumber(options.nearDistance);
  o["max_tilt_rad"] = exactNumber(options.maxTilt);
  o["r_min_m"] = exactNumber(options.rMin);
  o["r_max_m"] = exactNumber(options.rMax);
  o["height_m"] = exactNumber(options.height);
  file.context["scene_name"] = result.sceneName;
  file.context["resolution_m"] = exactNumber(result.resolution);
  file.context["field_build_s"] = exactNumber(result.fieldBuildS);
  file.records = YAML::Node(YAML::NodeType::Sequence);
  for (const CollisionBenchRow& r : result.rows) file.records.push_back(rowNode(r));
  return file;
}

std::vector<BenchFile> mergeCollisionBench(const std::vector<ShardFile>& shards) {
  const YAML::Node& o = shards.front().options;
  const std::string where = "collision shard options";
  // Only what the tables print is read back; the rest took part in the options comparison.
  CollisionBenchOptions options;
  if (readText(o["payload"], where + ": payload") != "none") options.payload = Payload{};
  options.seed = readCount(o["seed"], where + ": seed");
  options.margin = readNumber(o["margin_m"], where + ": margin_m");
  options.nearDistance = readNumber(o["near_distance_m"], where + ": near_distance_m");
  CollisionBenchResult result;
  const YAML::Node& first = shards.front().context;
  result.sceneName = readText(first["scene_name"], shards.front().dir + ": context.scene_name");
  result.resolution = readNumber(first["resolution_m"], shards.front().dir + ": context.resolution_m");
  for (const ShardFile& s : shards) {
    const std::string& at = s.dir;
    result.fieldBuildS =
        std::max(result.fieldBuildS, readNumber(s.context["field_build_s"], at + ": field_build_s"));
    if (s.shard.index == 1) result.rows.resize(s.records.size());
    if (s.records.size() != result.rows.size())
      throw InputError(at, "rows are not those of the other shards");
    for (std::size_t k = 0; k < result.rows.size(); ++k) addRow(result.rows[k], s.records[k], at);
  }
  return collisionBenchOutputs(result, options);
}

}  // namespace morphplan
