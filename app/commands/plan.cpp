// `morphplan plan`: front-end (+ optimizer + verification) on one scene, written as plan JSON.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/command.h"
#include "collision/field_cache.h"
#include "core/errors.h"
#include "core/plan_record.h"
#include "core/robot_model.h"
#include "core/scene.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"

namespace morphplan::app {
namespace {

struct PlanArgs {
  std::string scene, pipeline, frontend, start, goal, seed, out, csv, robot, robotConfig;
  std::optional<std::string> cache;
  bool frontendOnly = false;
  bool timings = false;
};

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** Writes the plan JSON (and the CSV) and completes the timings: the JSON records as its write
 *  time the building of its own text (samples included); the returned timings also hold the
 *  file writes, and the total up to the end. */
StageTimings writeOutputs(const PlanRecord& rec, const PlanArgs& a, Clock::time_point t0);

std::string samplesCsv(const PlanRecord& rec) {
  std::ostringstream out;
  out.precision(9);
  out << "t,x,y,z,vx,vy,vz,ax,ay,az,jx,jy,jz,r,r_dot,r_ddot,qw,qx,qy,qz,wx,wy,wz\n";
  if (rec.trajectory.empty()) return out.str();
  for (const FlatSample& s : sampleTrajectory(rec.trajectory, 0.01, rec.yaw)) {
    out << s.t;
    for (const Eigen::Vector3d* v : {&s.p, &s.v, &s.a, &s.jerk})
      out << ',' << v->x() << ',' << v->y() << ',' << v->z();
    out << ',' << s.r << ',' << s.rDot << ',' << s.rDdot;
    for (int i = 0; i < 4; ++i) out << ',' << s.q(i);
    out << ',' << s.omega.x() << ',' << s.omega.y() << ',' << s.omega.z() << '\n';
  }
  return out.str();
}

void checkOutputPath(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.has_parent_path() && !fs::is_directory(p.parent_path()))
    throw InputError(option, "directory of '" + path + "' does not exist");
  if (fs::is_directory(p)) throw InputError(option, "'" + path + "' is a directory");
}

/** `timing <stage>_s <value>` per stage, on stdout after the status lines. */
void printTimings(const StageTimings& t) {
  for (const auto& [name, seconds] : t.entries()) std::cout << "timing " << name << "_s " << seconds << '\n';
}

int runPlan(const PlanArgs& a) {
  const auto t0 = Clock::now();
  // Every input is validated before any planning, and outputs are written only at the end.
  checkOutputPath(a.out, "--out");
  if (!a.csv.empty()) checkOutputPath(a.csv, "--csv");
  if (a.robot.empty() != a.robotConfig.empty())
    throw InputError(a.robot.empty() ? "--robot" : "--robot-config",
                     "--robot and --robot-config go together");
  QueryOverrides overrides;
  if (!a.start.empty()) overrides.start = parseVector3(a.start, "--start");
  if (!a.goal.empty()) overrides.goal = parseVector3(a.goal, "--goal");
  if (!a.seed.empty()) overrides.seed = parseSeed(a.seed, "--seed");
  overrides.cacheDir = resolveCacheDir(a.cache);

  const ScenePtr scene = loadScene(a.scene);
  const PipelineConfig pipeline = loadPipeline(a.pipeline);
  const RobotModelPtr robot =
      a.robot.empty() ? RobotModel::loadDefault() : RobotModel::load(a.robot, a.robotConfig);
  PluginRegistry registry = makeBuiltinRegistry();
  loadPipelinePlugins(pipeline, registry);
  PlanRunOptions options;
  options.frontendOnly = a.frontendOnly;
  options.verbose = true;
  if (!a.frontend.empty()) {
    const auto names = registry.frontEndNames();
    if (std::find(names.begin(), names.end(), a.frontend) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError("--frontend", "unknown front-end '" + a.frontend + "' (known: " + list + ")");
    }
    options.frontendType = a.frontend;
  }
  std::cerr << "planning on " << scene->name << " with " << pipeline.name << " (mode "
            << toString(pipeline.radiusMode) << ")\n";
  const PlanRunResult run = runPlanPipeline(scene, robot, pipeline, registry, overrides, options);
  const PlanRecord& rec = run.record;
  const StageTimings timings = writeOutputs(rec, a, t0);
  std::cerr << "status " << toString(rec.status) << (rec.message.empty() ? "" : ": ") << rec.message << " ("
            << rec.wallTimeS << " s)\n";
  if (rec.status == PlanStatus::Success && !a.frontendOnly) {
    std::cout << "status success\n";
    for (const char* key :
         {"total_cost", "pce", "rce", "sorr", "time_cost", "energy_kj", "duration_s", "min_clearance_m",
          "max_speed", "max_acc", "frontend_time_s", "optimizer_time_s", "verify_time_s"}) {
      const auto it = rec.metrics.find(key);
      if (it != rec.metrics.end()) std::cout << key << ' ' << it->second << '\n';
    }
  } else {
    std::cout << "status " << toString(rec.status) << '\n';
  }
  if (a.timings) printTimings(timings);
  return exitCodeOf(rec.status);
}

StageTimings writeOutputs(const PlanRecord& rec, const PlanArgs& a, Clock::time_point t0) {
  const auto w0 = Clock::now();
  StageTimings t = rec.timings.value_or(StageTimings{});
  nlohmann::json j = toJson(rec);
  t.writeS = secondsSince(w0);
  t.totalS = secondsSince(t0);
  j["timings"] = toJson(t);
  writeFileAtomically(a.out, j.dump(1) + "\n");
  if (!a.csv.empty()) writeFileAtomically(a.csv, samplesCsv(rec));
  t.writeS = secondsSince(w0);
  t.totalS = secondsSince(t0);
  return t;
}

static CommandRegistrar reg(
    {"", "plan", "Plan a trajectory: front-end, optimizer, exact verification", [](CLI::App& cmd) {
       auto a = std::make_shared<PlanArgs>();
       cmd.add_option("--scene", a->scene, "Scene YAML or .bt/.ot map")->required();
       cmd.add_option("--pipeline", a->pipeline, "Pipeline YAML")->required();
       cmd.add_option("--frontend", a->frontend, "Override the front-end type");
       cmd.add_option("--start", a->start, "Start position x,y,z");
       cmd.add_option("--goal", a->goal, "Goal position x,y,z");
       cmd.add_option("--seed", a->seed, "Random seed");
       cmd.add_flag("--frontend-only", a->frontendOnly, "Stop after the front-end");
       cmd.add_flag("--timings", a->timings,
                    "Print the wall time per stage (timing <stage>_s) after the status");
       cmd.add_option("--out", a->out, "Plan JSON to write")->required();
       cmd.add_option("--csv", a->csv, "100 Hz samples as CSV");
       cmd.add_option("--robot", a->robot, "Robot URDF (with --robot-config)");
       cmd.add_option("--robot-config", a->robotConfig, "Robot actuator YAML");
       cmd.add_option("--cache", a->cache, "Distance-field cache folder (default: $MORPHPLAN_CACHE_DIR)");
       return std::function<int()>([a] { return runPlan(*a); });
     }});

}  // namespace
}  // namespace morphplan::app
