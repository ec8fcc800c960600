#include "bench/table1_bench.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "core/errors.h"
#include "core/robot_model.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;

const char* const kModes[] = {"shape_adaptive", "max_size", "min_size"};
const char* const kMetricKeys[] = {"pce",
                                   "rce",
                                   "sorr",
                                   "time_cost",
                                   "total_cost",
                                   "energy_kj",
                                   "duration_s",
                                   "min_clearance_m",
                                   "max_speed",
                                   "max_acc",
                                   "frontend_time_s",
                                   "optimizer_time_s",
                                   "verify_time_s"};

// The per-mode query on a shared scene: same collision models, the mode's radius bounds and
// limits (what makePlanningProblem would build, without rebuilding the distance field).
PlanningProblem forMode(const PlanningProblem& base, const PipelineConfig& cfg) {
  PlanningProblem p = base;
  p.radiusMode = cfg.radiusMode;
  p.fixedRadius = cfg.fixedRadius;
  p.limits = cfg.limits;
  p.safetyMargin = cfg.safetyMargin;
  p.timeBudgetS = cfg.frontendTimeBudgetS;
  const double lo = p.lowerRadius(), hi = p.upperRadius();
  auto endpoint = [&](const std::optional<EndpointState>& e) {
    const double r = (e && e->radius) ? *e->radius : hi;
    return std::clamp(r, lo, hi);
  };
  p.startRadius = endpoint(p.scene->start);
  p.goalRadius = endpoint(p.scene->goal);
  return p;
}

void progressBar(std::ostream* out, int done, int total) {
  if (!out) return;
  const int width = 30, filled = total > 0 ? width * done / total : width;
  *out << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/"
       << total << std::flush;
  if (done == total) *out << "\n";
}

}  // namespace

std::string defaultPipelineDir() {
#ifdef MORPHPLAN_SOURCE_DIR
  const fs::path src = fs::path(MORPHPLAN_SOURCE_DIR) / "configs" / "pipelines";
  if (fs::is_directory(src)) return src.string();
#endif
#ifdef MORPHPLAN_INSTALL_DATADIR
  return (fs::path(MORPHPLAN_INSTALL_DATADIR) / "pipelines").string();
#else
  return "configs/pipelines";
#endif
}

std::string pipelineItemPath(const std::string& item) {
  std::error_code ec;
  if (fs::is_regular_file(item, ec)) return item;
  const fs::path shipped = fs::path(defaultPipelineDir()) / (item + ".yaml");
  if (fs::is_regular_file(shipped, ec)) return shipped.string();
  throw InputError("--pipelines",
                   "'" + item + "' is neither a pipeline file nor a pipeline of " + defaultPipelineDir());
}

std::string table1Markdown(const std::vector<Table1Row>& rows, const Table1Options& options) {
  std::ostringstream md;
  md.setf(std::ios::fixed);
  md.precision(2);
  md << "| mode | PCE | RCE | SORR | time cost | total cost | energy (kJ) | success | planning time (s) |\n";
  md << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    md << "| " << r.mode << " | " << r.pce << " | " << r.rce << " | " << r.sorr << " | " << r.timeCost
       << " | " << r.totalCost << " | " << r.energyKj << " | " << r.successes << "/" << r.runs << " | ";
    md.precision(3);
    md << r.planningTimeAllS << " |\n";
    md.precision(2);
  }
  md << "\nMeans over the " << (rows.empty() ? 0 : rows.front().commonRuns)
     << " scenes where all three modes verified; narrow_gaps seeds " << options.seed << ".."
     << options.seed + options.runs - 1
     << "; planning time = front-end + optimizer + verification, mean over all runs.\n";
  return md.str();
}

Table1Runs runTable1Scenes(const Table1Options& options) {
  if (options.runs < 1) throw InputError("--runs", "must be at least 1");
  std::vector<PipelineConfig> configs;
  for (const char* mode : kModes)
    configs.push_back(loadPipeline((fs::path(options.pipelineDir) / (std::string(mode) + ".yaml")).string()));
  PluginRegistry registry = makeBuiltinRegistry();
  for (const auto& c : configs) loadPipelinePlugins(c, registry);
  if (options.frontend) {
    const auto names = registry.frontEndNames();
    if (std::find(names.begin(), names.end(), *options.frontend) == names.end())
      throw InputError("--frontend", "unknown front-end '" + *options.frontend + "'");
  }
  const RobotModelPtr robot = RobotModel::loadDefault();
  Table1Runs out;
  for (const auto& c : configs) out.modes.push_back(c.name);
  PlanRunOptions runOptions;
  runOptions.frontendType = options.frontend;
  int mine = 0, done = 0;
  for (int k = 0; k < options.runs; ++k) mine += options.shard.owns(k) ? 1 : 0;
  progressBar(options.progress, 0, mine);
  for (int k = 0; k < options.runs; ++k) {
    if (!options.shard.owns(k)) continue;
    Table1SceneRun scene;
    scene.run = static_cast<std::size_t>(k);
    scene.seed = options.seed + static_cast<std::uint64_t>(k);
    const ScenePtr map = std::make_shared<Scene>(generateScene("narrow_gaps", scene.seed));
    QueryOverrides overrides;
    overrides.seed = scene.seed;
    overrides.cacheDir = options.cacheDir;
    const PlanningProblem base = makePlanningProblem(map, robot, configs[0], overrides);
    for (const auto& config : configs) {
      const PlanRunResult r = runPlanPipeline(forMode(base, config), config, registry, runOptions);
      Table1ModeRun mode;
      mode.status = toString(r.record.status);
      mode.success = r.success();
      mode.planningTimeS = r.record.wallTimeS;
      mode.metrics = r.record.metrics;
      scene.modes.push_back(std::move(mode));
    }
    out.scenes.push_back(std::move(scene));
    progressBar(options.progress, ++done, mine);
  }
  return out;
}

std::vector<Table1Row> table1Rows(const Table1Runs& runs) {
  const std::size_t nModes = runs.modes.size();
  std::vector<Table1Row> rows(nModes);
  std::vector<std::map<std::string, double>> sums(nModes);
  for (std::size_t m = 0; m < nModes; ++m) rows[m].mode = runs.modes[m];
  for (const Table1SceneRun& scene : runs.scenes) {
    bool all = true;
    for (std::size_t m = 0; m < nModes; ++m) {
      const Table1ModeRun& r = scene.modes.at(m);
      rows[m].runs++;
      rows[m].planningTimeAllS += r.planningTimeS;
      if (r.success) rows[m].successes++;
      all = all && r.success;
    }
    if (!all) continue;
    for (std::size_t m = 0; m < nModes; ++m) {
      rows[m].commonRuns++;
      for (const auto& [key, value] : scene.modes[m].metrics) sums[m][key] += value;
      sums[m]["planning_time_s"] += scene.modes[m].planningTimeS;
    }
  }
  for (std::size_t m = 0; m < nModes; ++m) {
    Table1Row& r = rows[m];
    const double n = std::max(1, r.commonRuns);
    auto mean = [&](const char* key) { return sums[m][key] / n; };
    r.pce = mean("pce");
    r.rce = mean("rce");
    r.sorr = mean("sorr");
    r.timeCost = mean("time_cost");
    r.totalCost = mean("total_cost");
    r.energyKj = mean("energy_kj");
    r.planningTimeS = mean("planning_time_s");
    r.planningTimeAllS /= std::max(1, r.runs);
  }
  return rows;
}

std::string table1RunsCsv(const Table1Runs& runs) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "run,seed,mode,status,planning_time_s";
  for (const char* k : kMetricKeys) csv << ',' << k;
  csv << '\n';
  for (const Table1SceneRun& scene : runs.scenes) {
    for (std::size_t m = 0; m < scene.modes.size(); ++m) {
      const Table1ModeRun& r = scene.modes[m];
      csv << scene.run << ',' << scene.seed << ',' << runs.modes[m] << ',' << r.status << ','
          << r.planningTimeS;
      for (const char* key : kMetricKeys) {
        const auto it = r.metrics.find(key);
        csv << ',';
        if (it != r.metrics.end()) csv << it->second;
      }
      csv << '\n';
    }
  }
  return csv.str();
}

std::string table1Csv(const std::vector<Table1Row>& rows) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "mode,runs,successes,success_rate,common_runs,pce,rce,sorr,time_cost,total_cost,energy_kj,planning_"
         "time_s\n";
  for (const auto& r : rows)
    csv << r.mode << ',' << r.runs << ',' << r.successes << ',' << double(r.successes) / r.runs << ','
        << r.commonRuns << ',' << r.pce << ',' << r.rce << ',' << r.sorr << ',' << r.timeCost << ','
        << r.totalCost << ',' << r.energyKj << ',' << r.planningTimeAllS << '\n';
  return csv.str();
}

std::vector<BenchFile> table1Outputs(const Table1Options& options, const Table1Runs& runs) {
  const std::vector<Table1Row> rows = table1Rows(runs);
  std::string md = "# Table I (measured)\n\n" + table1Markdown(rows, options);
  if (options.shard.count > 1)
    md += "\nShard " + options.shard.text() + " only: scenes k with k mod " +
          std::to_string(options.shard.count) + " = " + std::to_string(options.shard.index - 1) + ".\n";
  return {{"table1_runs.csv", table1RunsCsv(runs)},
          {"table1.csv", table1Csv(rows)},
          {"table1.md", md},
          {kShardFileName, shardFileText(table1ShardFile(options, runs))}};
}

}  // namespace morphplan
