#include "bench/table1_bench.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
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

namespace {

// The row's means over the runs where every mode verified (`sums`: metric -> sum over them),
// and its planning time over all runs.
void finishMeans(Table1Row& r, std::map<std::string, double>& sums) {
  const double n = std::max(1, r.commonRuns);
  auto mean = [&](const char* key) { return sums[key] / n; };
  r.pce = mean("pce");
  r.rce = mean("rce");
  r.sorr = mean("sorr");
  r.timeCost = mean("time_cost");
  r.totalCost = mean("total_cost");
  r.energyKj = mean("energy_kj");
  r.planningTimeS = mean("planning_time_s");
  r.planningTimeAllS /= std::max(1, r.runs);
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

// Writes dir/name through a temporary file, so a failure leaves no partial file.
void writeOutput(const std::string& dir, const std::string& name, const std::string& text) {
  const fs::path p = fs::path(dir) / name;
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out) throw InputError(p.string(), "cannot write file");
  }
  fs::rename(tmp, p);
}

}  // namespace

std::vector<Table1Row> runTable1(const Table1Options& options) {
  if (options.runs < 1) throw InputError("--runs", "must be at least 1");
  if (options.outDir.empty()) throw InputError("--out", "an output directory is required");
  std::error_code ec;
  fs::create_directories(options.outDir, ec);
  if (!fs::is_directory(options.outDir))
    throw InputError("--out", "cannot create directory '" + options.outDir + "'");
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

  std::ostringstream runsCsv;
  runsCsv.precision(10);
  runsCsv << "run,seed,mode,status,planning_time_s";
  for (const char* k : kMetricKeys) runsCsv << ',' << k;
  runsCsv << '\n';

  const int nModes = 3;
  std::vector<Table1Row> rows(nModes);
  std::vector<std::map<std::string, double>> sums(nModes);
  for (int m = 0; m < nModes; ++m) rows[m].mode = configs[m].name;
  PlanRunOptions runOptions;
  runOptions.frontendType = options.frontend;
  progressBar(options.progress, 0, options.runs);
  for (int k = 0; k < options.runs; ++k) {
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(k);
    const ScenePtr scene = std::make_shared<Scene>(generateScene("narrow_gaps", seed));
    QueryOverrides overrides;
    overrides.seed = seed;
    const PlanningProblem base = makePlanningProblem(scene, robot, configs[0], overrides);
    std::vector<PlanRunResult> results;
    for (int m = 0; m < nModes; ++m) {
      results.push_back(runPlanPipeline(forMode(base, configs[m]), configs[m], registry, runOptions));
      const PlanRunResult& r = results.back();
      rows[m].runs++;
      rows[m].planningTimeAllS += r.record.wallTimeS;
      if (r.success()) rows[m].successes++;
      runsCsv << k << ',' << seed << ',' << rows[m].mode << ',' << toString(r.record.status) << ','
              << r.record.wallTimeS;
      for (const char* key : kMetricKeys) {
        const auto it = r.record.metrics.find(key);
        runsCsv << ',';
        if (it != r.record.metrics.end()) runsCsv << it->second;
      }
      runsCsv << '\n';
    }
    const bool all =
        std::all_of(results.begin(), results.end(), [](const PlanRunResult& r) { return r.success(); });
    if (all) {
      for (int m = 0; m < nModes; ++m) {
        rows[m].commonRuns++;
        for (const auto& [key, value] : results[m].record.metrics) sums[m][key] += value;
        sums[m]["planning_time_s"] += results[m].record.wallTimeS;
      }
    }
    progressBar(options.progress, k + 1, options.runs);
  }
  for (int m = 0; m < nModes; ++m) finishMeans(rows[m], sums[m]);
  writeOutput(options.outDir, "table1_runs.csv", runsCsv.str());
  writeOutput(options.outDir, "table1.csv", table1Csv(rows));
  writeOutput(options.outDir, "table1.md", "# Table I (measured)\n\n" + table1Markdown(rows, options));
  return rows;
}

}  // namespace morphplan
