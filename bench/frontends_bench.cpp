#include "bench/frontends_bench.h"

#include <ompl/config.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <iterator>
#include <sstream>

#include "core/errors.h"
#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/planning_query.h"

namespace morphplan {

namespace {

struct Sample {
  Eigen::Vector4d x, v, a;
};

Sample hermite(const Waypoint& w0, const Waypoint& w1, double s) {
  Eigen::Vector4d p0, p1, v0, v1;
  p0 << w0.p, w0.r;
  p1 << w1.p, w1.r;
  v0 << w0.v, w0.vr;
  v1 << w1.v, w1.vr;
  const double T = w1.t - w0.t;
  Sample out{p0 + s * (p1 - p0), Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
  if (!(w0.hasVelocity && w1.hasVelocity) || T <= 0.0) return out;
  const double s2 = s * s, s3 = s2 * s;
  out.x =
      (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * T * v0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * T * v1;
  out.v = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * T * v0 + (-6 * s2 + 6 * s) * p1 +
           (3 * s2 - 2 * s) * T * v1) /
          T;
  out.a = ((12 * s - 6) * p0 + (6 * s - 4) * T * v0 + (-12 * s + 6) * p1 + (6 * s - 2) * T * v1) / (T * T);
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

const PlanStatus kStatuses[] = {PlanStatus::Success,          PlanStatus::NoPath,
                                PlanStatus::Timeout,          PlanStatus::OutOfNodes,
                                PlanStatus::StartInCollision, PlanStatus::GoalInCollision,
                                PlanStatus::OptimizerFailed,  PlanStatus::VerificationFailed,
                                PlanStatus::Unreachable};

int statusIndex(PlanStatus s) {
  for (int i = 0; i < static_cast<int>(std::size(kStatuses)); ++i)
    if (kStatuses[i] == s) return i;
  return 0;
}

// Smallest radius along the path and its time-weighted mean (trapezoids between waypoints).
void radiusSummary(const std::vector<Waypoint>& wps, FrontendsBenchRun& run) {
  double minR = 1e9, area = 0.0, duration = 0.0;
  for (std::size_t k = 0; k < wps.size(); ++k) {
    minR = std::min(minR, wps[k].r);
    if (k > 0) {
      const double dt = wps[k].t - wps[k - 1].t;
      area += 0.5 * dt * (wps[k].r + wps[k - 1].r);
      duration += dt;
    }
  }
  run.minRadius = minR;
  run.meanRadius = duration > 0.0 ? area / duration : minR;
}

}  // namespace

bool verifyFrontEndPath(const PlanningProblem& problem, const std::vector<Waypoint>& wps, double stepM,
                        bool& withinLimits) {
  withinLimits = true;
  const DynamicLimits& L = problem.limits;
  for (std::size_t i = 0; i + 1 < wps.size(); ++i) {
    const Waypoint &a = wps[i], &b = wps[i + 1];
    double length = (b.p - a.p).norm() + std::abs(b.r - a.r);
    if (a.hasVelocity && b.hasVelocity) length += (a.v.norm() + b.v.norm()) * (b.t - a.t);
    const int steps = std::max(1, static_cast<int>(std::ceil(length / stepM)));
    for (int k = 0; k <= steps; ++k) {
      const Sample s = hermite(a, b, static_cast<double>(k) / steps);
      BodyPose pose;
      pose.position = s.x.head<3>();
      pose.radius = s.x[3];
      if (problem.collision.checker->inCollision(pose)) return false;
      if (a.hasVelocity && b.hasVelocity) {
        const double tol = 1e-3;
        if (s.v.head<3>().norm() > L.maxVel * (1 + tol) || s.a.head<3>().norm() > L.maxAcc * (1 + tol) ||
            std::abs(s.v[3]) > L.maxRadiusRate * (1 + tol) || std::abs(s.a[3]) > L.maxRadiusAcc * (1 + tol))
          withinLimits = false;
      }
    }
  }
  return true;
}

FrontendsBenchResult runFrontendsBench(const FrontendsBenchOptions& options, std::ostream& progress) {
  if (options.runs < 1) throw InputError("--runs", "must be at least 1");
  if (!(options.budgetS > 0.0)) throw InputError("--budget-s", "must be positive");
  PluginRegistry registry = makeBuiltinRegistry();
  FrontendsBenchResult result;
  result.frontends = options.frontends.empty() ? registry.frontEndNames() : options.frontends;
  const auto known = registry.frontEndNames();
  for (const auto& f : result.frontends)
    if (std::find(known.begin(), known.end(), f) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--frontends", "unknown front-end '" + f + "' (known: " + list + ")");
    }
  {
    const std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%a %b %d %H:%M:%S %Y", std::gmtime(&now));
    result.startedAt = buf;
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    result.host = host;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const RobotModelPtr robot = RobotModel::loadDefault();
  SceneGeneratorOptions sceneOptions;
  sceneOptions.length = options.length;
  sceneOptions.rMin = robot->minRadius();
  sceneOptions.rMax = robot->maxRadius();
  std::size_t mine = 0, done = 0;
  for (int i = 0; i < options.runs; ++i) mine += options.shard.owns(i) ? 1 : 0;
  const std::size_t total = mine * result.frontends.size();
  for (int i = 0; i < options.runs; ++i) {
    if (!options.shard.owns(i)) continue;
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(i);
    auto scene = std::make_shared<Scene>(generateScene(options.preset, seed, sceneOptions));
    PipelineConfig cfg;
    cfg.path = "bench";
    cfg.radiusMode = options.mode;
    cfg.frontendTimeBudgetS = options.budgetS;
    QueryOverrides overrides;
    overrides.seed = seed;
    overrides.cacheDir = options.cacheDir;
    const PlanningProblem problem = makePlanningProblem(scene, robot, cfg, overrides);
    for (const auto& name : result.frontends) {
      if (options.progress) {
        const int width = 30, filled = static_cast<int>(width * done / std::max<std::size_t>(1, total));
        progress << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done
                 << "/" << total << " " << name << " seed " << seed << "        " << std::flush;
      }
      FrontEndPtr fe = registry.makeFrontEnd(name, Params(YAML::Node(YAML::NodeType::Map), "bench: " + name));
      const auto start = std::chrono::steady_clock::now();
      const FrontEndResult res = fe->plan(problem);
      FrontendsBenchRun run;
      run.frontend = name;
      run.run = static_cast<std::size_t>(i);
      run.seed = seed;
      run.status = res.status;
      run.timeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      run.nodes = res.stats.expandedNodes;
      if (res.success()) {
        run.length = res.stats.pathLength;
        run.cost = res.stats.cost;
        run.waypoints = res.waypoints.size();
        radiusSummary(res.waypoints, run);
        run.verified = verifyFrontEndPath(problem, res.waypoints, 0.02, run.withinLimits);
      }
      result.runs.push_back(run);
      ++done;
    }
  }
  if (options.progress)
    progress << "\r[" << std::string(30, '#') << "] " << done << "/" << total << " done"
             << std::string(30, ' ') << "\n";
  result.totalTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::string frontendsBenchOmplLog(const FrontendsBenchResult& result, const FrontendsBenchOptions& options) {
  std::ostringstream o;
  std::size_t runsPerPlanner = 0;
  for (const auto& r : result.runs) runsPerPlanner += r.frontend == result.frontends.front() ? 1 : 0;
  // The Debian build leaves OMPL_VERSION empty; the numeric parts are reliable.
  o << "OMPL version " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION
    << "\n";
  o << "Experiment morphplan_frontends_" << options.preset << "\n";
  // OMPL writes "<name> <TYPE> = <value>"; its statistics script splits on " = ".
  o << "2 experiment properties\n";
  o << "field_length REAL = " << num(options.length) << "\n";
  o << "first_seed INTEGER = " << options.seed << "\n";
  o << "Running on " << result.host << "\n";
  o << "Starting at " << result.startedAt << "\n";
  o << "<<<|\n"
    << "morphplan bench frontends: preset " << options.preset << ", mode " << toString(options.mode)
    << ", scene seeds " << options.seed << ".." << options.seed + static_cast<std::uint64_t>(options.runs) - 1
    << ", paths re-checked with FCL at 2 cm\n"
    << "|>>>\n";
  o << "<<<|\n|>>>\n";
  o << options.seed << " is the random seed\n";
  o << num(options.budgetS) << " seconds per run\n";
  o << "0 MB per run\n";
  o << runsPerPlanner << " runs per planner\n";
  o << num(result.totalTimeS) << " seconds spent to collect the data\n";
  o << "1 enum type\n";
  o << "status";
  for (PlanStatus s : kStatuses) o << "|" << toString(s);
  o << "\n";
  o << result.frontends.size() << " planners\n";
  const char* props[] = {"time REAL",
                         "solved BOOLEAN",
                         "status ENUM",
                         "solution length REAL",
                         "solution cost REAL",
                         "min radius REAL",
                         "mean radius REAL",
                         "graph states INTEGER",
                         "solution segments INTEGER",
                         "correct solution BOOLEAN",
                         "within limits BOOLEAN"};
  for (const auto& name : result.frontends) {
    o << name << "\n";
    o << "0 common properties\n";
    o << std::size(props) << " properties for each run\n";
    for (const char* p : props) o << p << "\n";
    std::vector<const FrontendsBenchRun*> runs;
    for (const auto& r : result.runs)
      if (r.frontend == name) runs.push_back(&r);
    o << runs.size() << " runs\n";
    for (const auto* r : runs) {
      const bool ok = r->status == PlanStatus::Success;
      o << num(r->timeS) << "; " << (ok ? 1 : 0) << "; " << statusIndex(r->status) << "; "
        << (ok ? num(r->length) : "") << "; " << (ok ? num(r->cost) : "") << "; "
        << (ok ? num(r->minRadius) : "") << "; " << (ok ? num(r->meanRadius) : "") << "; " << r->nodes << "; "
        << (ok ? std::to_string(r->waypoints > 0 ? r->waypoints - 1 : 0) : "") << "; "
        << (ok ? (r->verified ? "1" : "0") : "") << "; " << (ok ? (r->withinLimits ? "1" : "0") : "")
        << "; \n";
    }
    o << ".\n";
  }
  return o.str();
}

std::string frontendsBenchCsv(const FrontendsBenchResult& result) {
  std::ostringstream o;
  o << "frontend,seed,status,time_s,length_m,cost,min_radius_m,mean_radius_m,nodes,verified,within_limits\n";
  for (const auto& r : result.runs)
    o << r.frontend << "," << r.seed << "," << toString(r.status) << "," << num(r.timeS) << ","
      << num(r.length) << "," << num(r.cost) << "," << num(r.minRadius) << "," << num(r.meanRadius) << ","
      << r.nodes << "," << (r.verified ? 1 : 0) << "," << (r.withinLimits ? 1 : 0) << "\n";
  return o.str();
}

std::string frontendsBenchMarkdown(const FrontendsBenchResult& result, const FrontendsBenchOptions& options) {
  std::ostringstream o;
  o << "# Front-end benchmark: " << options.preset << " (" << options.length << " m), mode "
    << toString(options.mode) << ", " << options.runs << " seeds from " << options.seed << ", budget "
    << options.budgetS << " s\n\n";
  if (options.shard.count > 1)
    o << "Shard " << options.shard.text() << " only: scenes i with i mod " << options.shard.count << " = "
      << options.shard.index - 1 << ".\n\n";
  o << "| front-end | success | median time (s) | median time solved (s) | median length (m) | mean min "
       "radius (m) | "
       "mean mean radius (m) | median nodes | FCL-verified | within limits |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|\n";
  o << std::fixed;
  for (const auto& name : result.frontends) {
    std::vector<double> times, solvedTimes, lengths, nodes;
    double minR = 0.0, meanR = 0.0;
    int n = 0, ok = 0, verified = 0, limits = 0;
    for (const auto& r : result.runs) {
      if (r.frontend != name) continue;
      ++n;
      times.push_back(r.timeS);
      nodes.push_back(static_cast<double>(r.nodes));
      if (r.status != PlanStatus::Success) continue;
      ++ok;
      solvedTimes.push_back(r.timeS);
      lengths.push_back(r.length);
      minR += r.minRadius;
      meanR += r.meanRadius;
      verified += r.verified;
      limits += r.withinLimits;
    }
    o << "| " << name << " | " << ok << "/" << n << " | " << std::setprecision(4) << median(times) << " | "
      << median(solvedTimes) << " | " << std::setprecision(2) << median(lengths) << " | "
      << std::setprecision(3) << (ok ? minR / ok : std::nan("")) << " | " << (ok ? meanR / ok : std::nan(""))
      << " | " << std::setprecision(0) << median(nodes) << " | " << verified << "/" << ok << " | " << limits
      << "/" << ok << " |\n";
  }
  o << "\nTotal " << std::setprecision(1) << result.totalTimeS
    << " s. Times are wall-clock per run; anytime OMPL planners use "
       "their whole budget. `within limits` only means something for front-ends that report velocities "
       "(kinodynamic_astar, ompl_sst); geometric paths are time-allocated rest-to-rest.\n";
  return o.str();
}

std::vector<BenchFile> frontendsBenchOutputs(const FrontendsBenchResult& result,
                                             const FrontendsBenchOptions& options) {
  return {{"frontends.log", frontendsBenchOmplLog(result, options)},
          {"frontends.csv", frontendsBenchCsv(result)},
          {"frontends.md", frontendsBenchMarkdown(result, options)},
          {kShardFileName, shardFileText(frontendsBenchShardFile(result, options))}};
}

}  // namespace morphplan
