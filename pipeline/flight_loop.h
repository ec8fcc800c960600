#pragma once
// The planner in the loop (issue 16): the 6-DoF simulator at 1 kHz, the controller at its own
// rate, the range sensor at its rate feeding the incremental known map, receding-horizon
// replanning at a fixed rate (and at once when the committed trajectory becomes unsafe in the
// updated map), the verified safe stop when no verified plan arrives, and the truth monitor
// (exact FCL against the TRUE scene) at every simulation step. Simulated time drives
// everything: the same seed gives the same flight whatever the wall clock did.
#include <cstdint>
#include <optional>
#include <string>

#include "core/robot_model.h"
#include "core/scene.h"
#include "pipeline/fly_log.h"
#include "pipeline/heading.h"
#include "pipeline/pipeline_config.h"
#include "pipeline/sensed_obstacles.h"
#include "pipeline/truth_monitor.h"
#include "plugins/api/registry.h"
#include "sim/disturbances.h"

namespace morphplan {

/** Settings of one flight. */
struct FlightOptions {
  /** Range sensor YAML (configs/sensors/); empty: no sensor (only with a full prior). */
  std::string sensorPath;
  /** What is known before take-off: nothing, or the whole true scene. */
  enum class Prior { None, Full } prior = Prior::None;
  /** Prior map used with Prior::Full instead of the true scene (e.g. a scene without a wall
   *  that the truth has); null: the truth itself. */
  ScenePtr priorScene;
  std::uint64_t seed = 1;
  double replanRateHz = 10.0;
  /** Arc length of the guide to the local goal, m. */
  double horizonM = 12.0;
  /** Simulated time after which the run ends with status "timeout", s. */
  double maxFlightTimeS = 120.0;
  double simDt = 0.001;
  DisturbanceSettings disturbances;
  /** Registered controller type and its parameters (null node: defaults). */
  std::string controllerType;
  YAML::Node controllerParams;
  /** Wall-time bound on one plan, s; a later plan counts as no plan. 0 (default): only the
   *  pipeline's budgets apply, which keeps the flight deterministic. */
  double replanDeadlineS = 0.0;
  /** Front-end budget of one replan, s (the pipeline's own when smaller; 0: the pipeline's).
   *  A local search that needs longer is of no use at 10 Hz, and a failing one would spend the
   *  pipeline's whole budget (1 s in the shipped files). Wall time: it binds only when the
   *  search fails or the machine is slow. */
  double replanFrontendBudgetS = 0.1;
  /** A scan older than this (sensor blind or failed) stops planning: the robot stops, s. */
  double maxScanAgeS = 0.5;
  /** With no verified plan for this long while at rest, the run ends "stuck", s. */
  double stuckAfterS = 10.0;
  /** Goal reached: within this distance of the goal, m, and slower than goalSpeedMps. */
  double goalToleranceM = 0.2;
  double goalSpeedMps = 0.2;
  /** The guide's cost factor for steps through space not known free (>= 1): it prefers seen
   *  space to assumed space. */
  double guideUnknownCostFactor = 3.0;
  /** The local goal is first sought with this much more clearance than the safety margin (a
   *  rest point from which the camera sees more), then with the margin alone; when no guide
   *  point fits either way, the nearest known-free point within 1 m that fits with the
   *  stand-off is taken (the robot backs off), m. */
  double localGoalStandoffM = 0.25;
  /** After this many replans in a row without progress ("no_progress": the local goal is where
   *  the robot rests), the unknown voxels within frontierDropRadiusM of the first not-known-free
   *  point on the guide are blocked for the guide: it gives up a way the sensor cannot reveal
   *  from where the robot stands (e.g. above the top of the field of view) and routes elsewhere. */
  int frontierDropAfterReplans = 5;
  double frontierDropRadiusM = 0.3;
  /** Yaw at take-off (and held throughout without the heading schedule), rad. */
  double yaw = 0.0;
  /** The heading schedule ("look where you go", pipeline/heading.h): the yaw of every commit
   *  turns toward where the robot goes, or scans when slow with nothing to look at. Used only
   *  for a yaw-symmetric body (yawSymmetricBody) and a controller that follows a heading;
   *  otherwise the yaw stays `yaw`. Off by default: with it on, 2 of the 9 narrow_gaps flights
   *  of docs/bench_notes/fly.md (seed 2, max_size and min_size) ended in a true collision after
   *  the geometric controller lost attitude (tilt 35-80 deg while the reference asked < 3 m/s^2);
   *  not diagnosed yet, so it stays opt-in. */
  bool lookWhereYouGo = false;
  HeadingOptions heading;
  /** Moving obstacles (issue 17): sensed or known motion, prediction inflation. */
  SensedObstacleOptions movingObstacles;
};

/** Outcome of a flight (fly.json). */
struct FlightSummary {
  /** "goal_reached", "collision", "timeout", "stuck" (CONTRACT). */
  std::string status;
  /** Why it ended (one line). */
  std::string message;
  /** Simulated time at the end (the goal time when reached), s. */
  double timeToGoalS = 0.0;
  /** Flown path length (true positions), m. */
  double pathLengthM = 0.0;
  double minTrueClearanceM = 0.0;
  int collisions = 0, replans = 0, safeStops = 0;
  /** Replans that produced no verified plan. */
  int failedReplans = 0;
  /** Replans started at once because the committed trajectory failed in the updated map. */
  int unsafeReplans = 0;
  /** Scans inserted into the map. */
  int scans = 0;
  double replanLatencyP50S = 0.0, replanLatencyP95S = 0.0, replanLatencyP99S = 0.0;
  double mapUpdateP50S = 0.0, mapUpdateP99S = 0.0;
  /** Largest stitch discontinuity over all commits (p, v, a, j, r, r'). */
  double maxStitchDiscontinuity = 0.0;
  double knownFraction = 0.0;
  std::optional<TruthCollision> firstCollision;
  /** Tracks and prediction errors, when the scene has moving obstacles (fly.json
   *  `sensed_obstacles`). */
  std::optional<SensedObstacleReport> sensedObstacles;
};

/** Flies the robot from the truth scene's start to its goal. InputError on bad settings (an
 *  unknown controller, a sensor file fault, a sensor rate above the simulation rate, no start
 *  or goal). `log`, when given, receives every row, commit and reveal. */
FlightSummary runFlight(ScenePtr truth, RobotModelPtr robot, const PipelineConfig& pipeline,
                        const PluginRegistry& registry, const FlightOptions& options,
                        FlightLog* log = nullptr);

}  // namespace morphplan
