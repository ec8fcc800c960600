// `morphplan track`: closed-loop simulation of one controller along a plan's trajectory.
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command.h"
#include "core/errors.h"
#include "core/plan_record.h"
#include "core/robot_model.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/closed_loop.h"
#include "pipeline/track_csv.h"
#include "sim/disturbances.h"

namespace morphplan::app {
namespace {

struct TrackArgs {
  std::string trajectory, controller, disturbances, params, seed = "1", out;
  double bound = 1.0;
};

int runTrack(const TrackArgs& a) {
  const std::uint64_t seed = parseSeed(a.seed, "--seed");
  if (!(a.bound > 0.0)) throw InputError("--divergence-bound", "must be > 0");
  const std::filesystem::path outPath(a.out);
  if (outPath.has_parent_path() && !std::filesystem::is_directory(outPath.parent_path()))
    throw InputError(a.out, "directory does not exist");  // before a long simulation, not after
  const PlanRecord plan = readPlanFile(a.trajectory);
  if (plan.trajectory.empty())
    throw InputError(a.trajectory, "plan has no trajectory (status or --frontend-only)");
  DisturbanceSettings dist;
  bool payloadFromFile = false;
  if (!a.disturbances.empty()) {
    dist = loadDisturbances(a.disturbances);
    payloadFromFile = dist.payloadEnabled;
  }
  if (plan.payload && !payloadFromFile) {
    // A post-grasp plan: the payload is carried from the start and the controller knows it.
    dist.payloadEnabled = true;
    dist.graspTime = 0.0;
    dist.payloadKnownToController = true;
    dist.payload = *plan.payload;
  }
  const PluginRegistry registry = makeBuiltinRegistry();
  ControllerPtr controller;
  if (!a.params.empty()) {
    const YAML::Node node = loadYamlFile(a.params);
    controller = registry.makeController(a.controller, Params(node, a.params));
  } else {
    controller = registry.makeController(a.controller, Params("--controller " + a.controller));
  }
  ClosedLoopOptions options;
  options.seed = seed;
  options.yaw = plan.yaw;
  options.divergenceBound = a.bound;
  const ClosedLoopResult result =
      runClosedLoop(RobotModel::loadDefault(), *controller, plan.trajectory, dist, options);
  writeFileAtomically(a.out, trackCsv(result, a.controller));
  std::cout << "rmse_m " << result.rmse << "\n";
  std::cout << "max_error_m " << result.maxError << "\n";
  std::cerr << "track: " << a.controller << ", " << result.rows.size() << " control steps, "
            << result.simulatedSeconds << " s simulated in " << result.wallSeconds << " s\n";
  if (result.diverged) {
    std::cerr << "error: diverged: " << result.divergence << "\n";
    return 1;
  }
  return 0;
}

static CommandRegistrar reg(
    {"", "track", "Closed-loop simulation of a controller along a plan's trajectory", [](CLI::App& cmd) {
       auto a = std::make_shared<TrackArgs>();
       cmd.add_option("--trajectory", a->trajectory, "Plan JSON with the trajectory")->required();
       cmd.add_option("--controller", a->controller, "Controller name (nmpc, nmpc_enhanced, geometric)")
           ->required();
       cmd.add_option("--disturbances", a->disturbances, "Disturbance YAML (configs/disturbances/)");
       cmd.add_option("--params", a->params, "Controller parameter YAML");
       cmd.add_option("--seed", a->seed, "Seed for gusts and sensor noise");
       cmd.add_option("--divergence-bound", a->bound, "Position error counted as divergence, m");
       cmd.add_option("--out", a->out, "Output CSV (one row per control step)")->required();
       return std::function<int()>([a] { return runTrack(*a); });
     }});

}  // namespace
}  // namespace morphplan::app
