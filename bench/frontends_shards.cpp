// The front-end benchmark's shard file and the merge of its shards.
#include "bench/bench_merge.h"
#include "bench/frontends_bench.h"
#include "core/errors.h"
#include "core/plan_record.h"

namespace morphplan {
namespace {

YAML::Node runNode(const FrontendsBenchRun& r) {
  YAML::Node n;
  n["frontend"] = r.frontend;
  n["status"] = toString(r.status);
  n["time_s"] = exactNumber(r.timeS);
  n["length_m"] = exactNumber(r.length);
  n["cost"] = exactNumber(r.cost);
  n["min_radius_m"] = exactNumber(r.minRadius);
  n["mean_radius_m"] = exactNumber(r.meanRadius);
  n["nodes"] = r.nodes;
  n["waypoints"] = r.waypoints;
  n["verified"] = r.verified ? 1 : 0;
  n["within_limits"] = r.withinLimits ? 1 : 0;
  return n;
}

FrontendsBenchRun runFromNode(const YAML::Node& n, std::size_t run, std::uint64_t seed,
                              const std::string& at) {
  FrontendsBenchRun r;
  r.run = run;
  r.seed = seed;
  r.frontend = readText(n["frontend"], at + ": frontend");
  r.status = parsePlanStatus(readText(n["status"], at + ": status"), at + ": status");
  r.timeS = readNumber(n["time_s"], at + ": time_s");
  r.length = readNumber(n["length_m"], at + ": length_m");
  r.cost = readNumber(n["cost"], at + ": cost");
  r.minRadius = readNumber(n["min_radius_m"], at + ": min_radius_m");
  r.meanRadius = readNumber(n["mean_radius_m"], at + ": mean_radius_m");
  r.nodes = readCount(n["nodes"], at + ": nodes");
  r.waypoints = readCount(n["waypoints"], at + ": waypoints");
  r.verified = readCount(n["verified"], at + ": verified") != 0;
  r.withinLimits = readCount(n["within_limits"], at + ": within_limits") != 0;
  return r;
}

}  // namespace

ShardFile frontendsBenchShardFile(const FrontendsBenchResult& result, const FrontendsBenchOptions& options) {
  ShardFile file;
  file.bench = "frontends";
  file.shard = options.shard;
  file.runs = static_cast<std::size_t>(options.runs);
  file.options["runs"] = options.runs;
  file.options["seed"] = std::to_string(options.seed);
  for (const std::string& f : result.frontends) file.options["frontends"].push_back(f);
  file.options["budget_s"] = exactNumber(options.budgetS);
  file.options["preset"] = options.preset;
  file.options["length_m"] = exactNumber(options.length);
  file.options["mode"] = toString(options.mode);
  file.context["started_at"] = result.startedAt;
  file.context["host"] = result.host;
  file.context["total_time_s"] = exactNumber(result.totalTimeS);
  file.records = YAML::Node(YAML::NodeType::Sequence);
  // One record per scene: every front-end's run on it, in front-end order.
  for (std::size_t k = 0; k < result.runs.size();) {
    YAML::Node scene;
    scene["run"] = result.runs[k].run;
    scene["seed"] = std::to_string(result.runs[k].seed);
    scene["results"] = YAML::Node(YAML::NodeType::Sequence);
    const std::size_t run = result.runs[k].run;
    for (; k < result.runs.size() && result.runs[k].run == run; ++k)
      scene["results"].push_back(runNode(result.runs[k]));
    file.records.push_back(scene);
  }
  return file;
}

std::vector<BenchFile> mergeFrontendsBench(const std::vector<ShardFile>& shards) {
  const YAML::Node& o = shards.front().options;
  const std::string where = "frontends shard options";
  FrontendsBenchOptions options;
  options.runs = static_cast<int>(readCount(o["runs"], where + ": runs"));
  options.seed = readCount(o["seed"], where + ": seed");
  options.budgetS = readNumber(o["budget_s"], where + ": budget_s");
  options.preset = readText(o["preset"], where + ": preset");
  options.length = readNumber(o["length_m"], where + ": length_m");
  options.mode = parseRadiusMode(readText(o["mode"], where + ": mode"), where + ": mode");
  FrontendsBenchResult result;
  for (const YAML::Node& f : o["frontends"]) result.frontends.push_back(readText(f, where + ": frontends"));
  options.frontends = result.frontends;
  const YAML::Node& first = shards.front().context;
  result.startedAt = readText(first["started_at"], shards.front().dir + ": context.started_at");
  result.host = readText(first["host"], shards.front().dir + ": context.host");
  // The CPU time the campaign spent, summed over the shards.
  for (const ShardFile& s : shards)
    result.totalTimeS += readNumber(s.context["total_time_s"], s.dir + ": context.total_time_s");
  for (const YAML::Node& scene : recordsInRunOrder(shards)) {
    const std::size_t run = readCount(scene["run"], "frontends record: run");
    const std::string at = "frontends record " + std::to_string(run);
    const std::uint64_t seed = readCount(scene["seed"], at + ": seed");
    if (scene["results"].size() != result.frontends.size())
      throw InputError(at, "needs one run per front-end");
    for (const YAML::Node& n : scene["results"]) result.runs.push_back(runFromNode(n, run, seed, at));
  }
  return frontendsBenchOutputs(result, options);
}

}  // namespace morphplan
