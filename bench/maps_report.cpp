// The tables of `bench maps`: maps.csv (one row per pair x pipeline) and maps.md (per pipeline).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "bench/maps_bench.h"
#include "core/errors.h"

namespace morphplan {
namespace {

std::string num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

/** RFC 4180: a field with a comma, quote or newline goes in quotes, quotes doubled. */
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

const MapsBenchPair& pairOf(const MapsBenchResult& result, std::size_t id) {
  for (const MapsBenchPair& p : result.pairs)
    if (p.id == id) return p;
  throw InputError("bench maps", "row of an unknown pair " + std::to_string(id));
}

/** Stages timed per plan (the others are one-off costs of the map and the pipeline). */
bool perPlanStage(const std::string& stage) {
  return stage == "reachability" || stage == "frontend" || stage == "optimizer" || stage == "verification" ||
         stage == "total";
}

void pipelineLine(std::ostream& o, const MapsBenchResult& result, const std::string& name) {
  std::map<std::string, int> statuses;
  int rows = 0, reachable = 0, reachableOk = 0, unreachableOk = 0, recheck = 0;
  std::map<std::string, std::vector<double>> times;
  std::vector<double> lengths, radii;
  for (const MapsBenchRow& r : result.rows) {
    if (r.pipeline != name) continue;
    ++rows;
    ++statuses[toString(r.status)];
    const bool ok = r.status == PlanStatus::Success;
    const bool reach = pairOf(result, r.pair).reachable;
    reachable += reach;
    reachableOk += reach && ok;
    unreachableOk += !reach && ok;
    recheck += ok && r.recheckFree;
    for (const auto& [stage, seconds] : r.timings.entries()) times[stage].push_back(seconds);
    lengths.push_back(r.pathLengthM);
    radii.push_back(r.minRadiusM);
  }
  std::string list;
  for (const auto& [status, n] : statuses)
    list += (list.empty() ? "" : ", ") + status + " " + std::to_string(n);
  const int ok = statuses.count("success") ? statuses.at("success") : 0;
  o << "| " << name << " | " << list << " | " << reachableOk << "/" << reachable << " | " << unreachableOk
    << " | " << recheck << "/" << ok << " | " << std::setprecision(3);
  for (const char* stage : {"reachability", "frontend", "optimizer", "verification", "total"})
    o << median(times[stage]) << " | ";
  o << std::setprecision(2) << median(lengths) << " | " << std::setprecision(3) << median(radii) << " |\n";
}

void setupLine(std::ostream& o, const MapsBenchResult& result, const std::string& name) {
  for (const MapsBenchRow& r : result.rows) {
    if (r.pipeline != name) continue;
    o << "| " << name << std::setprecision(3);
    for (const auto& [stage, seconds] : r.timings.entries())
      if (!perPlanStage(stage) && stage != "write") o << " | " << seconds;
    o << " |\n";
    return;
  }
}

}  // namespace

std::string mapsBenchCsv(const MapsBenchResult& result) {
  std::ostringstream o;
  o << "pair,start_x,start_y,start_z,goal_x,goal_y,goal_z,distance_m,reachable,reach_verdict,"
       "reach_check_time_s,pipeline,status,message";
  for (const auto& [stage, seconds] : StageTimings{}.entries())
    if (stage != "write") o << "," << stage << "_time_s";
  o << ",path_length_m,min_radius_m,attempts,recheck_free\n";
  for (const MapsBenchRow& r : result.rows) {
    const MapsBenchPair& p = pairOf(result, r.pair);
    o << p.id;
    for (const Eigen::Vector3d* v : {&p.start, &p.goal})
      o << "," << num(v->x()) << "," << num(v->y()) << "," << num(v->z());
    o << "," << num(p.distance()) << "," << (p.reachable ? 1 : 0) << "," << p.verdict << ","
      << num(p.reachTimeS) << "," << r.pipeline << "," << toString(r.status) << "," << csvField(r.message);
    for (const auto& [stage, seconds] : r.timings.entries())
      if (stage != "write") o << "," << num(seconds);
    o << "," << num(r.pathLengthM) << "," << num(r.minRadiusM) << "," << r.attempts << ","
      << (r.recheckFree ? 1 : 0) << "\n";
  }
  return o.str();
}

std::string mapsBenchMarkdown(const MapsBenchResult& result, const MapsBenchOptions& options) {
  std::size_t reachable = 0;
  for (const MapsBenchPair& p : result.pairs) reachable += p.reachable;
  std::ostringstream o;
  o << "# Map benchmark: " << result.mapName << " (" << options.map << "), " << result.pairs.size()
    << " pairs from seed " << options.seed << "\n\n";
  o << "Pairs: clearance >= " << result.clearanceM << " m, distance >= " << result.minDistanceM << " m ("
    << result.draws << " draws); " << reachable << "/" << result.pairs.size()
    << " reachable at r_min by the connectivity check.";
  if (options.shard.count > 1)
    o << " Shard " << options.shard.text() << " only: pairs i with i mod " << options.shard.count << " = "
      << options.shard.index - 1 << ".";
  o << "\n\n| pipeline | statuses | success among reachable | success among unreachable | FCL re-check free "
       "| "
       "median reachability (s) | median front-end (s) | median optimizer (s) | median verification (s) | "
       "median total (s) | median path length (m) | median min radius (m) |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : result.pipelines) pipelineLine(o, result, name);
  o << "\nOne-off costs, s (the map's load once; each pipeline's collision models once, reused by "
       "every pair):\n\n| pipeline | read | octree | field | FCL tree |\n|---|---|---|---|---|\n";
  for (const std::string& name : result.pipelines) setupLine(o, result, name);
  o << "\nTotal " << std::setprecision(4) << result.totalTimeS << " s on " << result.host << ", started "
    << result.startedAt << "; writing maps.csv took " << result.writeS
    << " s. Total per plan = the pipeline's wall time (reachability + front-end + optimizer + "
       "verification + metrics). Path length and minimum radius: medians over the verified plans.\n";
  return o.str();
}

std::vector<BenchFile> mapsBenchOutputs(const MapsBenchResult& result, const MapsBenchOptions& options) {
  return {{"maps.csv", mapsBenchCsv(result)},
          {"maps.md", mapsBenchMarkdown(result, options)},
          {kShardFileName, shardFileText(mapsBenchShardFile(result, options))}};
}

}  // namespace morphplan
