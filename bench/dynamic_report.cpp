// The tables of `bench dynamic`: per-run CSV, per-speed-and-variant rows as CSV and markdown.
#include <algorithm>
#include <sstream>

#include "bench/dynamic_bench.h"
#include "core/scene.h"

namespace morphplan {
namespace {

std::string speedText(double v) {
  return shortestDecimal(v);
}

std::string runsCsv(const DynamicRuns& runs) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "run,seed,speed_mps,variant,status,failed_check,success,has_trajectory,true_collision,time_to_goal_"
         "s,"
         "planning_time_s\n";
  for (const DynamicSceneRun& s : runs.scenes)
    for (std::size_t i = 0; i < s.variants.size(); ++i) {
      const DynamicVariantRun& v = s.variants[i];
      csv << s.run << ',' << s.seed << ',' << speedText(s.speedMps) << ',' << runs.variants[i] << ','
          << v.status << ',' << v.failedCheck << ',' << v.success << ',' << v.hasTrajectory << ','
          << v.trueCollision << ',' << v.timeToGoalS << ',' << v.planningTimeS << '\n';
    }
  return csv.str();
}

std::string rowsCsv(const std::vector<DynamicRow>& rows) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "speed_mps,variant,runs,successes,success_rate,colliding_successes,trajectories,colliding_"
         "trajectories,"
         "moving_obstacles_refusals,dynamic_unsupported,time_to_goal_s,planning_time_s\n";
  for (const DynamicRow& r : rows)
    csv << speedText(r.speedMps) << ',' << r.variant << ',' << r.runs << ',' << r.successes << ','
        << double(r.successes) / std::max(1, r.runs) << ',' << r.collidingSuccesses << ',' << r.trajectories
        << ',' << r.collidingTrajectories << ',' << r.movingRefusals << ',' << r.unsupported << ','
        << r.timeToGoalS << ',' << r.planningTimeS << '\n';
  return csv.str();
}

}  // namespace

std::vector<DynamicRow> dynamicRows(const DynamicRuns& runs) {
  std::vector<DynamicRow> rows;
  std::vector<double> speeds;
  for (const DynamicSceneRun& s : runs.scenes)
    if (std::find(speeds.begin(), speeds.end(), s.speedMps) == speeds.end()) speeds.push_back(s.speedMps);
  for (double speed : speeds)
    for (std::size_t i = 0; i < runs.variants.size(); ++i) {
      DynamicRow r;
      r.variant = runs.variants[i];
      r.speedMps = speed;
      for (const DynamicSceneRun& s : runs.scenes) {
        if (s.speedMps != speed) continue;
        const DynamicVariantRun& v = s.variants.at(i);
        r.runs++;
        r.planningTimeS += v.planningTimeS;
        r.trajectories += v.hasTrajectory;
        r.collidingTrajectories += v.hasTrajectory && v.trueCollision;
        r.movingRefusals += v.failedCheck == "moving_obstacles";
        r.unsupported += v.status == "dynamic_unsupported";
        if (!v.success) continue;
        r.successes++;
        r.collidingSuccesses += v.trueCollision;
        r.timeToGoalS += v.timeToGoalS;
      }
      r.timeToGoalS /= std::max(1, r.successes);
      r.planningTimeS /= std::max(1, r.runs);
      rows.push_back(r);
    }
  return rows;
}

std::string dynamicMarkdown(const std::vector<DynamicRow>& rows, const DynamicBenchOptions& options) {
  std::ostringstream md;
  md.setf(std::ios::fixed);
  md << "| speed (m/s) | variant | motion | success | true collisions (successes) | colliding trajectories | "
        "refused by moving_obstacles | dynamic_unsupported | time to goal (s) | planning time (s) |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const DynamicRow& r : rows) {
    const bool baseline = r.variant.find("+ignore_motion") != std::string::npos;
    md.precision(1);
    md << "| " << r.speedMps << " | " << r.variant << " | "
       << (baseline ? "ignored (frozen at t = 0)" : "known") << " | " << r.successes << "/" << r.runs << " | "
       << r.collidingSuccesses << " | " << r.collidingTrajectories << "/" << r.trajectories << " | "
       << r.movingRefusals << " | " << r.unsupported << " | ";
    md.precision(2);
    md << r.timeToGoalS << " | ";
    md.precision(3);
    md << r.planningTimeS << " |\n";
  }
  md << "\n`crossing` scenes, seeds " << options.seed << ".." << options.seed + options.runs - 1
     << " at every speed. True collisions: an FCL re-check of the trajectory every "
     << options.recheckStepS * 1e3
     << " ms against the static map and the moving shapes, independent of the verifier's sweep (counted "
        "among "
        "the successes, and among every trajectory the optimizer produced). Sensed motion: flights, "
        "`--sensed` (dynamic_sensed.md).\n";
  return md.str();
}

std::vector<BenchFile> dynamicOutputs(const DynamicBenchOptions& options, const DynamicRuns& runs) {
  const std::vector<DynamicRow> rows = dynamicRows(runs);
  std::string md = "# Moving obstacles (measured)\n\n" + dynamicMarkdown(rows, options);
  if (options.shard.count > 1)
    md += "\nShard " + options.shard.text() + " only: runs k with k mod " +
          std::to_string(options.shard.count) + " = " + std::to_string(options.shard.index - 1) + ".\n";
  return {{"dynamic_runs.csv", runsCsv(runs)},
          {"dynamic.csv", rowsCsv(rows)},
          {"dynamic.md", md},
          {kShardFileName, shardFileText(dynamicShardFile(options, runs))}};
}

}  // namespace morphplan
