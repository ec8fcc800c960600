// `morphplan fly`: closed-loop flight with on-board sensing, an incremental known map,
// receding-horizon replanning and a verified safe stop (pipeline/flight_loop.h).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command.h"
#include "core/errors.h"
#include "core/params.h"
#include "core/robot_model.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/flight_loop.h"
#include "pipeline/fly_log.h"
#include "sim/disturbances.h"

namespace morphplan::app {
namespace {

struct FlyArgs {
  std::string scene, pipeline, controller, params, disturbances, sensor, prior = "none", heading = "fixed",
                                                                         priorScene, seed = "1", out;
  double maxTimeS = 120.0, replanRateHz = 10.0, horizonM = 12.0, deadlineS = 0.0;
  /** Moving obstacles (issue 17). */
  bool sensedMotion = false, knownMotion = false;
  SensedObstacleOptions moving;
};

/** The shipped depth camera, when the sensor is not given. */
std::string defaultSensor() {
#ifdef MORPHPLAN_SOURCE_DIR
  const std::filesystem::path p =
      std::filesystem::path(MORPHPLAN_SOURCE_DIR) / "configs/sensors/depth_camera.yaml";
  if (std::filesystem::exists(p)) return p.string();
#endif
  throw InputError("--sensor", "no default sensor found: give --sensor FILE");
}

FlightOptions flightOptions(const FlyArgs& a) {
  FlightOptions o;
  o.seed = parseSeed(a.seed, "--seed");
  if (a.prior == "full")
    o.prior = FlightOptions::Prior::Full;
  else if (a.prior != "none")
    throw InputError("--prior", "expected none or full, got '" + a.prior + "'");
  if (!a.priorScene.empty()) {
    if (o.prior != FlightOptions::Prior::Full) throw InputError("--prior-scene", "needs --prior full");
    o.priorScene = loadScene(a.priorScene);
  }
  o.lookWhereYouGo = parseHeading(a.heading);
  o.sensorPath = a.sensor.empty() && o.prior == FlightOptions::Prior::None ? defaultSensor() : a.sensor;
  if (!(a.maxTimeS > 0.0)) throw InputError("--max-time", "must be > 0");
  if (!(a.replanRateHz > 0.0)) throw InputError("--replan-rate", "must be > 0");
  if (!(a.horizonM > 0.0)) throw InputError("--horizon", "must be > 0");
  if (!(a.deadlineS >= 0.0)) throw InputError("--replan-deadline", "must be >= 0");
  o.maxFlightTimeS = a.maxTimeS;
  o.replanRateHz = a.replanRateHz;
  o.horizonM = a.horizonM;
  o.replanDeadlineS = a.deadlineS;
  if (!a.disturbances.empty()) o.disturbances = loadDisturbances(a.disturbances);
  o.controllerType = a.controller;
  if (!a.params.empty()) o.controllerParams = loadYamlFile(a.params);
  if (a.sensedMotion && a.knownMotion) throw InputError("--sensed-motion", "conflicts with --known-motion");
  o.movingObstacles = a.moving;
  if (a.sensedMotion) o.movingObstacles.motion = SensedObstacleOptions::Motion::Sensed;
  if (a.knownMotion) o.movingObstacles.motion = SensedObstacleOptions::Motion::Known;
  o.movingObstacles.validate();
  return o;
}

int runFly(const FlyArgs& a) {
  namespace fs = std::filesystem;
  if (fs::exists(a.out) && !fs::is_directory(a.out))
    throw InputError("--out", "exists and is not a directory");
  const FlightOptions options = flightOptions(a);
  const ScenePtr truth = loadScene(a.scene);
  const PipelineConfig pipeline = loadPipeline(a.pipeline);
  PluginRegistry registry = makeBuiltinRegistry();
  loadPipelinePlugins(pipeline, registry);
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out)) throw InputError("--out", "cannot create directory " + a.out);

  FlightLog log;
  const FlightSummary summary =
      runFlight(truth, RobotModel::loadDefault(), pipeline, registry, options, &log);
  nlohmann::json meta = {
      {"pipeline", pipeline.name},
      {"controller", a.controller},
      {"sensor", options.sensorPath.empty() ? "none" : fs::path(options.sensorPath).stem().string()},
      {"seed", options.seed},
      {"prior", a.prior},
      {"scene", truth->name},
      {"disturbances", a.disturbances.empty() ? "none" : fs::path(a.disturbances).stem().string()}};
  const fs::path dir(a.out);
  writeFileAtomically((dir / "log.csv").string(), flightLogCsv(log));
  writeFileAtomically((dir / "committed.csv").string(), committedCsv(log));
  writeFileAtomically((dir / "map_reveals.csv").string(), mapRevealsCsv(log));
  nlohmann::json json = flightSummaryJson(summary, meta);
  if (summary.sensedObstacles) json["sensed_obstacles"] = sensedObstacleJson(*summary.sensedObstacles);
  writeFileAtomically((dir / "fly.json").string(), json.dump(2) + "\n");
  std::cout << "status " << summary.status << "\n";
  std::cout << "time_to_goal_s " << summary.timeToGoalS << "\n";
  std::cerr << "fly: " << summary.status << (summary.message.empty() ? "" : " (" + summary.message + ")")
            << ", " << summary.replans << " replans, " << summary.safeStops << " safe stops, "
            << summary.scans << " scans\n";
  return summary.status == "goal_reached" ? 0 : 1;
}

static CommandRegistrar reg(
    {"", "fly", "Closed-loop flight: sensing, incremental map, receding-horizon replanning, safe stop",
     [](CLI::App& cmd) {
       auto a = std::make_shared<FlyArgs>();
       cmd.add_option("--scene", a->scene, "True scene YAML (start and goal)")->required();
       cmd.add_option("--pipeline", a->pipeline, "Pipeline YAML (configs/pipelines/)")->required();
       cmd.add_option("--controller", a->controller, "Controller name (nmpc, nmpc_enhanced, geometric)")
           ->required();
       cmd.add_option("--params", a->params, "Controller parameter YAML");
       cmd.add_option("--disturbances", a->disturbances, "Disturbance YAML (configs/disturbances/)");
       cmd.add_option("--sensor", a->sensor, "Range sensor YAML (configs/sensors/; default depth_camera)");
       cmd.add_option("--prior", a->prior, "Map known before take-off: none (default) or full");
       cmd.add_option("--prior-scene", a->priorScene, "With --prior full: the prior map from this scene");
       cmd.add_option("--heading", a->heading,
                      "Yaw schedule: fixed (default, constant yaw) or look (turn toward where it goes)");
       cmd.add_option("--seed", a->seed, "Seed for sensor noise, gusts and planners");
       cmd.add_option("--max-time", a->maxTimeS, "Simulated time before status timeout, s (120)");
       cmd.add_option("--replan-rate", a->replanRateHz, "Replanning rate, Hz (10)");
       cmd.add_option("--horizon", a->horizonM, "Guide arc length to the local goal, m (12)");
       cmd.add_option("--replan-deadline", a->deadlineS,
                      "Wall-time bound on one plan, s; later plans count as none (0: off, deterministic)");
       cmd.add_flag("--sensed-motion", a->sensedMotion,
                    "Moving obstacles: plan on tracked, predicted obstacles (default with a sensor)");
       cmd.add_flag("--known-motion", a->knownMotion, "Moving obstacles: plan on the scene's true motion");
       cmd.add_option("--inflation-growth", a->moving.inflationGrowthMps,
                      "Growth of a prediction's inflation radius with prediction time, m/s (0.3)");
       cmd.add_option("--prediction-horizon", a->moving.predictionHorizonS,
                      "Prediction time whose inflation a plan uses, s (0.5)");
       cmd.add_option("--max-obstacle-speed", a->moving.maxObstacleSpeedMps,
                      "Speed bound of moving obstacles the tracker assumes, m/s (2)");
       cmd.add_option("--out", a->out, "Output directory (fly.json, log.csv, committed.csv, map_reveals.csv)")
           ->required();
       return std::function<int()>([a] { return runFly(*a); });
     }});

}  // namespace
}  // namespace morphplan::app
