// The map benchmark's shard file and the merge of its shards.
#include "bench/bench_merge.h"
#include "bench/maps_bench.h"
#include "core/errors.h"

namespace morphplan {
namespace {

YAML::Node vectorNode(const Eigen::Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int k = 0; k < 3; ++k) n.push_back(exactNumber(v[k]));
  return n;
}

Eigen::Vector3d vectorFrom(const YAML::Node& n, const std::string& at) {
  if (!n.IsSequence() || n.size() != 3) throw InputError(at, "expected 3 numbers");
  return Eigen::Vector3d(readNumber(n[0], at), readNumber(n[1], at), readNumber(n[2], at));
}

YAML::Node rowNode(const MapsBenchRow& r) {
  YAML::Node n;
  n["pipeline"] = r.pipeline;
  n["status"] = toString(r.status);
  n["message"] = r.message;
  for (const auto& [stage, seconds] : r.timings.entries()) n["timings"][stage] = exactNumber(seconds);
  n["path_length_m"] = exactNumber(r.pathLengthM);
  n["min_radius_m"] = exactNumber(r.minRadiusM);
  n["attempts"] = r.attempts;
  n["recheck_free"] = r.recheckFree ? 1 : 0;
  return n;
}

MapsBenchRow rowFrom(const YAML::Node& n, std::size_t pair, const std::string& at) {
  MapsBenchRow r;
  r.pair = pair;
  r.pipeline = readText(n["pipeline"], at + ": pipeline");
  r.status = parsePlanStatus(readText(n["status"], at + ": status"), at + ": status");
  r.message = readText(n["message"], at + ": message");
  for (const auto& [stage, seconds] : StageTimings{}.entries()) {
    (void)seconds;
    r.timings.set(stage, readNumber(n["timings"][stage], at + ": timings." + stage));
  }
  r.pathLengthM = readNumber(n["path_length_m"], at + ": path_length_m");
  r.minRadiusM = readNumber(n["min_radius_m"], at + ": min_radius_m");
  r.attempts = static_cast<int>(readCount(n["attempts"], at + ": attempts"));
  r.recheckFree = readCount(n["recheck_free"], at + ": recheck_free") != 0;
  return r;
}

}  // namespace

ShardFile mapsBenchShardFile(const MapsBenchResult& result, const MapsBenchOptions& options) {
  ShardFile file;
  file.bench = "maps";
  file.shard = options.shard;
  file.runs = static_cast<std::size_t>(options.pairs);
  file.options["map"] = options.map;
  file.options["pairs"] = options.pairs;
  file.options["seed"] = std::to_string(options.seed);
  file.options["min_distance_m"] = exactNumber(result.minDistanceM);
  file.options["clearance_m"] = exactNumber(result.clearanceM);
  for (const std::string& p : result.pipelines) file.options["pipelines"].push_back(p);
  file.context["map_name"] = result.mapName;
  file.context["draws"] = result.draws;
  file.context["started_at"] = result.startedAt;
  file.context["host"] = result.host;
  file.context["total_time_s"] = exactNumber(result.totalTimeS);
  file.context["write_time_s"] = exactNumber(result.writeS);
  file.records = YAML::Node(YAML::NodeType::Sequence);
  for (const MapsBenchPair& p : result.pairs) {
    YAML::Node pair;
    pair["run"] = p.id;
    pair["start"] = vectorNode(p.start);
    pair["goal"] = vectorNode(p.goal);
    pair["verdict"] = p.verdict;
    pair["reachable"] = p.reachable ? 1 : 0;
    pair["reach_check_time_s"] = exactNumber(p.reachTimeS);
    pair["results"] = YAML::Node(YAML::NodeType::Sequence);
    for (const MapsBenchRow& r : result.rows)
      if (r.pair == p.id) pair["results"].push_back(rowNode(r));
    file.records.push_back(pair);
  }
  return file;
}

std::vector<BenchFile> mergeMapsBench(const std::vector<ShardFile>& shards) {
  const YAML::Node& o = shards.front().options;
  const std::string where = "maps shard options";
  MapsBenchOptions options;
  options.map = readText(o["map"], where + ": map");
  options.pairs = static_cast<int>(readCount(o["pairs"], where + ": pairs"));
  options.seed = readCount(o["seed"], where + ": seed");
  MapsBenchResult result;
  result.minDistanceM = options.minDistanceM = readNumber(o["min_distance_m"], where + ": min_distance_m");
  result.clearanceM = readNumber(o["clearance_m"], where + ": clearance_m");
  options.clearanceM = result.clearanceM;
  for (const YAML::Node& p : o["pipelines"]) result.pipelines.push_back(readText(p, where + ": pipelines"));
  options.pipelines = result.pipelines;
  const ShardFile& first = shards.front();
  result.mapName = readText(first.context["map_name"], first.dir + ": context.map_name");
  result.draws = readCount(first.context["draws"], first.dir + ": context.draws");
  result.startedAt = readText(first.context["started_at"], first.dir + ": context.started_at");
  result.host = readText(first.context["host"], first.dir + ": context.host");
  // The time the campaign spent, summed over the shards.
  for (const ShardFile& s : shards) {
    result.totalTimeS += readNumber(s.context["total_time_s"], s.dir + ": context.total_time_s");
    result.writeS += readNumber(s.context["write_time_s"], s.dir + ": context.write_time_s");
  }
  for (const YAML::Node& n : recordsInRunOrder(shards)) {
    MapsBenchPair pair;
    pair.id = readCount(n["run"], "maps record: run");
    const std::string at = "maps record " + std::to_string(pair.id);
    pair.start = vectorFrom(n["start"], at + ": start");
    pair.goal = vectorFrom(n["goal"], at + ": goal");
    pair.verdict = readText(n["verdict"], at + ": verdict");
    pair.reachable = readCount(n["reachable"], at + ": reachable") != 0;
    pair.reachTimeS = readNumber(n["reach_check_time_s"], at + ": reach_check_time_s");
    if (n["results"].size() != result.pipelines.size()) throw InputError(at, "needs one row per pipeline");
    for (const YAML::Node& r : n["results"]) result.rows.push_back(rowFrom(r, pair.id, at));
    result.pairs.push_back(pair);
  }
  return mapsBenchOutputs(result, options);
}

}  // namespace morphplan
