#include "pipeline/flight_loop.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "collision/known_map.h"
#include "core/errors.h"
#include "core/flatness.h"
#include "pipeline/global_guide.h"
#include "pipeline/local_goal_choice.h"
#include "pipeline/replanner.h"
#include "pipeline/stitching.h"
#include "sim/quadrotor_simulator.h"
#include "sim/range_sensor.h"

namespace morphplan {
namespace {

/** A trajectory the controller follows, on the simulation clock from t0. */
struct Active {
  PiecewiseTrajectory trajectory;
  double t0 = 0.0;
  std::string kind;     // "hold", "plan", "safe_stop"
  SafeStopResult stop;  // plans only: the stop branching off one period after t0
  YawProfile yaw;       // the heading along it (same clock): planned at its commit
};

/** A one-piece trajectory resting at p with radius r (the hover before the first plan). */
PiecewiseTrajectory restAt(const Eigen::Vector3d& p, double r) {
  TrajectoryPiece piece;
  piece.duration = 1.0;
  piece.coefficients.row(0) << p.x(), p.y(), p.z(), r;
  return PiecewiseTrajectory({piece});
}

/** Nearest-rank percentile (0 for no values). */
double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * values.size()));
  return values[std::min(values.size() - 1, i == 0 ? 0 : i - 1)];
}

/** Directions on the unit sphere (Fibonacci lattice), for the free bubble at take-off. */
std::vector<Eigen::Vector3d> sphereDirections(int n) {
  std::vector<Eigen::Vector3d> d;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, rho = std::sqrt(1.0 - z * z);
    d.emplace_back(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  return d;
}

class FlightRun {
 public:
  FlightRun(ScenePtr truth, RobotModelPtr robot, const PipelineConfig& pipeline,
            const PluginRegistry& registry, const FlightOptions& options, FlightLog* log);
  FlightSummary run();

 private:
  void setUpSensor();
  void setUpMap();
  void setUpSimulator();
  bool scanDue(long k) const;
  void scan(double t);
  bool remainingUnsafe(const Active& a, double t) const;
  void replan(long k, double t);
  void commitFailure(long kc, double tc, const Active& base, const StitchState& start);
  void commit(long k);
  void rescan(double t);
  void logRow(double t, const ControllerInput& in);
  void event(const std::string& name) { events_ += (events_.empty() ? "" : ";") + name; }
  StitchState stateOf(const Active& a, double t) const;
  std::optional<std::vector<Eigen::Vector3d>> guidePath(const Eigen::Vector3d& from);
  void dropFrontier(const std::vector<Eigen::Vector3d>& path);
  void finish(FlightSummary& s, double t);

  ScenePtr truth_;
  RobotModelPtr robot_;
  const PipelineConfig& pipeline_;
  const PluginRegistry& registry_;
  FlightOptions options_;
  FlightLog* log_;
  Eigen::Vector3d start_, goal_;
  double startRadius_ = 0.0;
  std::unique_ptr<Replanner> replanner_;
  std::unique_ptr<KnownMap> map_;
  std::unique_ptr<GlobalGuide> guide_;
  std::unique_ptr<RangeSensor> sensor_;
  std::unique_ptr<QuadrotorSimulator> sim_;
  ControllerPtr controller_;
  std::unique_ptr<TruthMonitor> monitor_;
  /** The moving obstacles' sensing, prediction and truth check; null without any. */
  std::unique_ptr<SensedObstacles> sensed_;
  Active active_;
  std::optional<Active> pending_;
  long pendingStep_ = -1;
  int commitCount_ = 0;
  long periodSteps_ = 100, substeps_ = 10;
  long nextReplanStep_ = 0;
  int nextScan_ = 0;
  bool unsafe_ = false;
  double lastGoodScanT_ = 0.0, lastSuccessT_ = 0.0;
  std::string events_;
  /** The last guide path and the guide's obstacle count it was searched with. */
  std::vector<Eigen::Vector3d> guidePath_;
  std::size_t guideOccupied_ = 0;
  /** Replans in a row that found no local goal ahead. */
  int stalls_ = 0;
  /** The heading schedule is on (see FlightOptions::lookWhereYouGo); what to look at when slow
   *  (the first point of the guide not known free, else the local goal), from the last replan. */
  bool heading_ = false;
  std::optional<Eigen::Vector3d> lookAt_;
  std::vector<double> latencies_, mapUpdates_;
  FlightSummary summary_;
};

FlightRun::FlightRun(ScenePtr truth, RobotModelPtr robot, const PipelineConfig& pipeline,
                     const PluginRegistry& registry, const FlightOptions& options, FlightLog* log)
    : truth_(std::move(truth)),
      robot_(std::move(robot)),
      pipeline_(pipeline),
      registry_(registry),
      options_(options),
      log_(log) {
  if (!truth_->start || !truth_->goal)
    throw InputError(truth_->sourcePath, "the scene defines no start or goal");
  if (!(options_.simDt > 0.0)) throw InputError("sim_dt", "must be > 0");
  if (!(options_.replanRateHz > 0.0) || options_.replanRateHz * options_.simDt > 1.0)
    throw InputError("replan_rate_hz", "must be > 0 and not above the simulation rate");
  if (!(options_.horizonM > 0.0)) throw InputError("horizon_m", "must be > 0");
  start_ = truth_->start->position;
  goal_ = truth_->goal->position;
  const double periodS = 1.0 / options_.replanRateHz;
  periodSteps_ = std::max(1L, std::lround(periodS / options_.simDt));
  PipelineConfig local = pipeline_;
  if (options_.replanFrontendBudgetS > 0.0)
    local.frontendTimeBudgetS = std::min(local.frontendTimeBudgetS, options_.replanFrontendBudgetS);
  replanner_ = std::make_unique<Replanner>(robot_, std::move(local), registry_, periodSteps_ * options_.simDt,
                                           options_.replanDeadlineS);
  startRadius_ = std::clamp(truth_->start->radius.value_or(replanner_->upperRadius()),
                            replanner_->lowerRadius(), replanner_->upperRadius());
  setUpSensor();
  setUpMap();
  setUpSimulator();
  std::optional<Payload> payload;
  if (pipeline_.usePayload) payload = pipeline_.payload ? pipeline_.payload : Payload{};
  monitor_ = std::make_unique<TruthMonitor>(truth_, robot_, payload);
  if (!truth_->dynamicObstacles.empty()) {
    BodyShape shape{robot_->height(), payload};
    sensed_ = std::make_unique<SensedObstacles>(truth_->dynamicObstacles, shape, options_.movingObstacles,
                                                sensor_ != nullptr, truth_->bounds);
    if (sensor_) sensed_->attach(*sensor_);
  }
}

void FlightRun::setUpSensor() {
  if (options_.sensorPath.empty()) {
    if (options_.prior != FlightOptions::Prior::Full)
      throw InputError("--sensor", "a flight without a sensor needs --prior full");
    return;
  }
  RangeSensorConfig config = loadRangeSensorConfig(options_.sensorPath);
  requireRateWithinSimulation(config, options_.simDt);
  sensor_ = std::make_unique<RangeSensor>(std::move(config), truth_->octree, options_.seed);
}

void FlightRun::setUpMap() {
  BodyShape shape;
  shape.height = robot_->height();
  if (pipeline_.usePayload) shape.payload = pipeline_.payload ? pipeline_.payload : Payload{};
  std::shared_ptr<const octomap::OcTree> prior;
  if (options_.prior == FlightOptions::Prior::Full)
    prior = options_.priorScene ? options_.priorScene->octree : truth_->octree;
  map_ = std::make_unique<KnownMap>(truth_->bounds, truth_->resolution, pipeline_.fieldMaxDistance, shape,
                                    prior);
  guide_ = std::make_unique<GlobalGuide>(truth_->bounds, truth_->resolution, replanner_->lowerRadius());
  guide_->setKnowledge(
      [this](const Eigen::Vector3d& p) { return map_->gridKnowledge(p) == VoxelKnowledge::Free; },
      options_.guideUnknownCostFactor);
  if (prior) {
    for (auto it = prior->begin_leafs(), end = prior->end_leafs(); it != end; ++it) {
      if (!prior->isNodeOccupied(*it)) continue;
      const double size = it.getSize(), res = truth_->resolution;
      const int n = std::max(1, static_cast<int>(std::lround(size / res)));
      const Eigen::Vector3d lo(it.getX() - 0.5 * size, it.getY() - 0.5 * size, it.getZ() - 0.5 * size);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          for (int l = 0; l < n; ++l)
            guide_->markOccupied(lo + res * Eigen::Vector3d(i + 0.5, j + 0.5, l + 0.5));
    }
  }
  // The robot stands where it starts: that much space is known free before the first scan.
  const double bubble = replanner_->upperRadius() + 3.0 * truth_->resolution;
  std::vector<Eigen::Vector3d> ends;
  for (const Eigen::Vector3d& d : sphereDirections(600)) ends.push_back(start_ + bubble * d);
  map_->insertScan(start_, {}, ends, bubble);
}

void FlightRun::setUpSimulator() {
  sim_ = std::make_unique<QuadrotorSimulator>(robot_, options_.disturbances, options_.simDt, options_.seed);
  VehicleState s0;
  s0.p = start_;
  sim_->reset(s0, startRadius_, Eigen::Vector4d::Zero());
  const MassProperties mp = sim_->massProperties();
  const Eigen::Matrix4d H = robot_->allocation(sim_->radius(), mp.com);
  Eigen::Vector4d w;
  w << mp.mass * kGravity, Eigen::Vector3d::Zero();
  sim_->reset(s0, startRadius_, H.inverse() * w);
  active_ = Active{restAt(start_, startRadius_), 0.0, "hold", {}, YawProfile(options_.yaw)};
  const Params params = options_.controllerParams && options_.controllerParams.IsMap()
                            ? Params(options_.controllerParams, "--controller " + options_.controllerType)
                            : Params("--controller " + options_.controllerType);
  controller_ = registry_.makeController(options_.controllerType, params);
  controller_->reset(robot_, sim_->controllerPayload(), active_.trajectory);
  // A controller that cannot follow a heading flies at yaw 0: then the loop holds 0 as well.
  const bool follows = controller_->setYawProfile(active_.yaw);
  if (!follows) options_.yaw = 0.0, active_.yaw = YawProfile(0.0);
  std::optional<Payload> payload;
  if (pipeline_.usePayload) payload = pipeline_.payload ? pipeline_.payload : Payload{};
  heading_ = options_.lookWhereYouGo && follows && yawSymmetricBody(payload);
  const double period = controller_->period();
  if (!(period > 0.0)) throw InputError("--controller", "non-positive control period");
  substeps_ = std::max(1L, std::lround(period / options_.simDt));
  if (log_) log_->committed.push_back({commitCount_++, 0.0, active_.kind, active_.trajectory, 0.0});
  if (log_) log_->headings.push_back({0.0, 0.0, active_.yaw});
}

StitchState FlightRun::stateOf(const Active& a, double t) const {
  StitchState s = stateAt(a.trajectory, t - a.t0, a.t0);
  s.timeS = t;
  return s;
}

std::optional<std::vector<Eigen::Vector3d>> FlightRun::guidePath(const Eigen::Vector3d& from) {
  // No new obstacle since the last search: the old path from its point nearest `from` (the
  // search is the costly part of a replan on a large map), unless the robot is far off it.
  if (!guidePath_.empty() && guide_->occupiedCount() == guideOccupied_) {
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < guidePath_.size(); ++i)
      if ((guidePath_[i] - from).norm() < (guidePath_[nearest] - from).norm()) nearest = i;
    if ((guidePath_[nearest] - from).norm() < 0.5) {
      std::vector<Eigen::Vector3d> path{from};
      path.insert(path.end(), guidePath_.begin() + static_cast<std::ptrdiff_t>(nearest) + 1,
                  guidePath_.end());
      if (path.size() < 2) path.push_back(goal_);
      return path;
    }
  }
  auto path = guide_->path(from, goal_);
  guideOccupied_ = guide_->occupiedCount();
  guidePath_ = path ? *path : std::vector<Eigen::Vector3d>{};
  return path;
}

void FlightRun::dropFrontier(const std::vector<Eigen::Vector3d>& path) {
  stalls_ = 0;
  const auto knownFree = [&](const Eigen::Vector3d& p) {
    return map_->gridKnowledge(p) == VoxelKnowledge::Free;
  };
  const std::optional<Eigen::Vector3d> frontier = firstNotKnownFree(path, options_.horizonM, knownFree);
  if (!frontier) return;
  const double res = truth_->resolution, r = options_.frontierDropRadiusM;
  const int k = static_cast<int>(std::ceil(r / res));
  const Eigen::Vector3d c = guide_->voxelCentre(*frontier);
  std::size_t dropped = 0;
  for (int dx = -k; dx <= k; ++dx)
    for (int dy = -k; dy <= k; ++dy)
      for (int dz = -k; dz <= k; ++dz) {
        const Eigen::Vector3d p = c + res * Eigen::Vector3d(dx, dy, dz);
        if (res * Eigen::Vector3d(dx, dy, dz).norm() > r + 1e-9) continue;
        if (map_->gridKnowledge(p) == VoxelKnowledge::Unknown && guide_->markOccupied(p)) ++dropped;
      }
  if (dropped > 0) event("frontier_dropped");
}

bool FlightRun::scanDue(long k) const {
  return sensor_ && k * options_.simDt >= nextScan_ / sensor_->config().rateHz - 1e-9;
}

void FlightRun::scan(double t) {
  ++nextScan_;
  const VehicleState& s = sim_->state();
  const RangeScan scan = sensor_->scan(s.p, s.q, t);
  if (sensed_) sensed_->onScan(scan, t);
  if (scan.blind) return;
  lastGoodScanT_ = t;
  const MapUpdateStats stats = map_->insertScan(scan.origin, scan.hits, scan.freeEnds, scan.maxRangeM);
  ++summary_.scans;
  mapUpdates_.push_back(stats.totalS);
  MapReveal reveal{t, {}};
  for (const Eigen::Vector3d& h : scan.hits)
    if (map_->observedOccupied(h) && guide_->markOccupied(h)) reveal.voxels.push_back(guide_->voxelCentre(h));
  if (log_ && !reveal.voxels.empty()) log_->reveals.push_back(std::move(reveal));
  const bool movingUnsafe =
      sensed_ && sensed_->sensed() &&
      (sensed_->remainingUnsafe(active_.trajectory, active_.t0, t, options_.yaw) ||
       (pending_ && sensed_->remainingUnsafe(pending_->trajectory, pending_->t0, t, options_.yaw)));
  if (movingUnsafe ||
      (stats.changed && (remainingUnsafe(active_, t) || (pending_ && remainingUnsafe(*pending_, t))))) {
    unsafe_ = true;
    event("unsafe");
  }
}

bool FlightRun::remainingUnsafe(const Active& a, double t) const {
  // Past its end a trajectory holds its last pose: that pose is checked too.
  const double T = a.trajectory.duration(), from = std::min(T, std::max(0.0, t - a.t0));
  std::vector<BodyPose> poses;
  for (double u = from; u <= T + 1e-9; u += 0.01) {
    BodyPose pose;
    const Eigen::Vector4d s = a.trajectory.evaluate(u, 0);
    pose.position = s.head<3>();
    pose.radius = s(3);
    pose.rotation = attitudeFromAcceleration(a.trajectory.evaluate(u, 2).head<3>(), a.yaw.at(u).yaw);
    poses.push_back(pose);
  }
  return !map_->checker()->checkSequence(poses).collisionFree;
}

void FlightRun::replan(long k, double t) {
  unsafe_ = false;
  nextReplanStep_ = k + periodSteps_;
  const long kc = k + periodSteps_;
  const double tc = kc * options_.simDt;
  const Active& base = active_;  // replans wait for a pending commit (see run())
  const StitchState start = stateOf(base, tc);
  ++summary_.replans;
  event("replan");
  std::string why;
  std::optional<LocalGoal> local;
  if (sensor_ && t - lastGoodScanT_ > options_.maxScanAgeS) {
    why = "stale_map";
  } else if (const auto path = guidePath(start.p); !path) {
    why = "no_guide_path";
  } else {
    LocalGoalSettings settings;
    settings.horizonM = options_.horizonM;
    settings.rLow = replanner_->lowerRadius();
    settings.rHigh = replanner_->upperRadius();
    settings.margin = pipeline_.safetyMargin;
    settings.standoffM = options_.localGoalStandoffM;
    settings.stepM = truth_->resolution;
    local = chooseLocalGoal(*path, start.p, *map_, settings);
    auto knownFree = [&](const Eigen::Vector3d& p) { return map_->knowledge(p) == VoxelKnowledge::Free; };
    lookAt_ = firstNotKnownFree(*path, options_.horizonM, knownFree);
    if (!lookAt_ && local) lookAt_ = local->position;
    if (!local)
      why = "no_local_goal";
    else if ((local->position - start.p).norm() < 0.05 && start.v.norm() < 0.05)
      why = "no_progress";
    stalls_ = why == "no_progress" ? stalls_ + 1 : 0;
    if (stalls_ >= options_.frontierDropAfterReplans) dropFrontier(*path);
  }
  if (why.empty()) {
    if (sensed_)
      replanner_->setMovingObstacles(sensed_->forPlanning(tc, start.p, start.r, pipeline_.safetyMargin));
    ReplanResult result = replanner_->plan(*map_, start, local->position, local->radius,
                                           options_.seed + static_cast<std::uint64_t>(summary_.replans));
    latencies_.push_back(result.latencyS);
    if (result.success) {
      pending_ = Active{std::move(result.trajectory), tc, "plan", std::move(result.safeStop),
                        YawProfile(options_.yaw)};
      pendingStep_ = kc;
      lastSuccessT_ = t;
      return;
    }
    why = result.status;
  }
  ++summary_.failedReplans;
  event("replan_failed:" + why);
  commitFailure(kc, tc, base, start);
}

// Stopping or at rest without a new plan: the position reference stays, the heading turns
// anew toward what the guide needs seen (or scans), so the camera reveals more from where the
// robot waits instead of staring at the patch that stalled it.
void FlightRun::rescan(double t) {
  if (!heading_) return;
  const double u = t - active_.t0;
  active_.yaw = planHeading(active_.trajectory, active_.yaw.at(u), u, lookAt_, options_.heading);
  controller_->setYawProfile(active_.yaw);
  if (log_) log_->headings.push_back({t, active_.t0, active_.yaw});
}

void FlightRun::commitFailure(long kc, double tc, const Active& base, const StitchState& start) {
  if (base.kind != "plan") {  // already stopping or at rest: keep following it
    rescan(kc * options_.simDt - periodSteps_ * options_.simDt);
    return;
  }
  SafeStopResult stop;
  double t0 = tc;
  // The stop prepared with the plan, when it branches off right here and is still safe.
  if (base.stop.verified && std::abs(base.t0 + periodSteps_ * options_.simDt - tc) < 1e-9 &&
      !remainingUnsafe(Active{base.stop.trajectory, tc, "safe_stop", {}, YawProfile(options_.yaw)}, tc)) {
    stop = base.stop;
  } else {
    stop = replanner_->stopFrom(*map_, start);
  }
  if (!stop.verified) {
    event("stop_unverified");
    if (!base.stop.verified) return;
    stop = base.stop;  // the precomputed one, verified on the older map: better than flying on
    t0 = base.t0 + periodSteps_ * options_.simDt;
    kc = std::lround(t0 / options_.simDt);
    if (kc * options_.simDt <= tc - periodSteps_ * options_.simDt) return;  // its branch point has passed
  }
  pending_ = Active{stop.trajectory, t0, "safe_stop", {}, YawProfile(options_.yaw)};
  pendingStep_ = kc;
}

void FlightRun::commit(long k) {
  const double t = k * options_.simDt;
  const double jump = stitchDiscontinuity(active_.trajectory, t - active_.t0, pending_->trajectory);
  summary_.maxStitchDiscontinuity = std::max(summary_.maxStitchDiscontinuity, jump);
  const YawState yaw = active_.yaw.at(t - active_.t0);
  active_ = std::move(*pending_);
  active_.yaw = heading_ ? planHeading(active_.trajectory, yaw, 0.0, lookAt_, options_.heading)
                         : YawProfile(options_.yaw);
  pending_.reset();
  pendingStep_ = -1;
  if (active_.kind == "safe_stop") {
    ++summary_.safeStops;
    event("safe_stop");
  } else {
    event("commit");
  }
  if (!controller_->replaceReference(active_.trajectory))
    controller_->reset(robot_, sim_->controllerPayload(), active_.trajectory);
  controller_->setYawProfile(active_.yaw);
  if (log_) log_->headings.push_back({t, active_.t0, active_.yaw});
  if (log_) log_->committed.push_back({commitCount_++, active_.t0, active_.kind, active_.trajectory, jump});
}

void FlightRun::logRow(double t, const ControllerInput& in) {
  (void)in;
  if (!log_) {
    events_.clear();
    return;
  }
  FlightLogRow row;
  row.t = t;
  const VehicleState& s = sim_->state();
  row.p = s.p;
  row.v = s.v;
  row.q = s.q;
  row.r = sim_->radius();
  const double u = t - active_.t0;
  const Eigen::Vector4d ref = active_.trajectory.evaluate(u, 0);
  row.pRef = ref.head<3>();
  row.vRef = u <= active_.trajectory.duration() ? Eigen::Vector3d(active_.trajectory.evaluate(u, 1).head<3>())
                                                : Eigen::Vector3d::Zero();
  row.rRef = ref(3);
  row.yawRef = active_.yaw.at(u).yaw;
  row.events = std::move(events_);
  events_.clear();
  log_->rows.push_back(std::move(row));
}

void FlightRun::finish(FlightSummary& s, double t) {
  s.timeToGoalS = t;
  s.minTrueClearanceM = monitor_->minimumClearanceM();
  s.knownFraction = map_->knownFraction();
  s.replanLatencyP50S = percentile(latencies_, 0.50);
  s.replanLatencyP95S = percentile(latencies_, 0.95);
  s.replanLatencyP99S = percentile(latencies_, 0.99);
  s.mapUpdateP50S = percentile(mapUpdates_, 0.50);
  s.mapUpdateP99S = percentile(mapUpdates_, 0.99);
  if (sensed_) s.sensedObstacles = sensed_->report();
}

FlightSummary FlightRun::run() {
  const long maxSteps = std::lround(options_.maxFlightTimeS / options_.simDt);
  Eigen::Vector3d previous = sim_->state().p;
  for (long k = 0;; ++k) {
    const double t = k * options_.simDt;
    if (k == pendingStep_) commit(k);
    const VehicleState& s = sim_->state();
    summary_.pathLengthM += (s.p - previous).norm();
    previous = s.p;
    auto hit = monitor_->check(t, s.p, s.q, sim_->radius());
    if (!hit && sensed_) hit = sensed_->truthContact(t, s.p, s.q, sim_->radius());
    if (hit) {
      summary_.collisions = 1;
      summary_.firstCollision = hit;
      summary_.status = "collision";
      summary_.message = "true collision at t = " + std::to_string(t) + " s";
      event("collision");
    } else if ((s.p - goal_).norm() < options_.goalToleranceM && s.v.norm() < options_.goalSpeedMps) {
      summary_.status = "goal_reached";
      event("goal_reached");
    } else if (!s.p.allFinite()) {
      summary_.status = "stuck";
      summary_.message = "non-finite state at t = " + std::to_string(t) + " s";
    } else if (k >= maxSteps) {
      summary_.status = "timeout";
      summary_.message = "no goal after " + std::to_string(options_.maxFlightTimeS) + " s";
    } else if (t - lastSuccessT_ > options_.stuckAfterS && s.v.norm() < 0.05) {
      summary_.status = "stuck";
      summary_.message = "no verified plan for " + std::to_string(options_.stuckAfterS) + " s at rest";
    }
    if (!summary_.status.empty()) {
      logRow(t, ControllerInput{});
      finish(summary_, t);
      return summary_;
    }
    if (scanDue(k)) scan(t);
    // A replan stitches onto the active trajectory, so it waits until a pending one took over.
    if ((k >= nextReplanStep_ || unsafe_) && !pending_) {
      if (unsafe_) ++summary_.unsafeReplans;
      replan(k, t);
    }
    if (k % substeps_ == 0) {
      ControllerInput in = sim_->measure();
      logRow(t, in);
      in.t -= active_.t0;  // the controller's reference runs on the active trajectory's clock
      sim_->setRotorCommand(controller_->computeThrusts(in));
    }
    const double u = std::min(t - active_.t0, active_.trajectory.duration());
    sim_->setRadiusReference(active_.trajectory.evaluate(u, 0)(3));
    sim_->step();
  }
}

}  // namespace

FlightSummary runFlight(ScenePtr truth, RobotModelPtr robot, const PipelineConfig& pipeline,
                        const PluginRegistry& registry, const FlightOptions& options, FlightLog* log) {
  FlightRun run(std::move(truth), std::move(robot), pipeline, registry, options, log);
  return run.run();
}

}  // namespace morphplan
