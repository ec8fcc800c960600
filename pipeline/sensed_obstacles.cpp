#include "pipeline/sensed_obstacles.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "collision/moving_obstacle_fcl.h"
#include "collision/moving_obstacles.h"
#include "core/errors.h"
#include "core/flatness.h"
#include "sim/moving_obstacle_rays.h"

namespace morphplan {
namespace {

/** Tracker settings: the shapes per label from the truth (the perception front-end that labels
 *  the returns is assumed to know each object's class and size, see obstacle_tracker.h). */
ObstacleTrackerConfig trackerConfig(const std::vector<DynamicObstacle>& truth, const SensedObstacleOptions& o,
                                    const std::optional<Bounds>& bounds) {
  ObstacleTrackerConfig c;
  c.bounds = bounds;
  c.shapes = truth;
  c.marginM = o.inflationMarginM;
  c.inflationGrowthMps = o.inflationGrowthMps;
  c.maxObstacleSpeedMps = o.maxObstacleSpeedMps;
  c.dropAfterS = o.trackDropAfterS;
  return c;
}

/** Check step along a trajectory for remainingUnsafe, s (0.1 m at 5 m/s relative speed, well
 *  under the smallest moving shape; the planner's own checks are finer). */
constexpr double kCheckStepS = 0.02;

}  // namespace

void SensedObstacleOptions::validate() const {
  if (!std::isfinite(inflationGrowthMps) || inflationGrowthMps < 0.0)
    throw InputError("--inflation-growth", "must be a finite number of m/s >= 0");
  if (!std::isfinite(inflationMarginM) || inflationMarginM < 0.0)
    throw InputError("--inflation-margin", "must be a finite number of m >= 0");
  if (!std::isfinite(maxObstacleSpeedMps) || !(maxObstacleSpeedMps > 0.0))
    throw InputError("--max-obstacle-speed", "must be a finite number of m/s > 0");
  if (!std::isfinite(predictionHorizonS) || !(predictionHorizonS > 0.0))
    throw InputError("--prediction-horizon", "must be a finite number of s > 0");
}

SensedObstacleOptions::Motion parseObstacleMotion(const std::string& text, const std::string& option) {
  if (text == "sensed") return SensedObstacleOptions::Motion::Sensed;
  if (text == "known") return SensedObstacleOptions::Motion::Known;
  throw InputError(option, "expected sensed or known, got '" + text + "'");
}

nlohmann::json sensedObstacleJson(const SensedObstacleReport& r) {
  const PredictionErrorStats& e = r.errors;
  return {{"motion", r.motion},
          {"obstacles", r.obstacles},
          {"tracks", r.tracks},
          {"live_tracks", r.liveTracks},
          {"scans", r.scans},
          {"moving_returns", r.movingReturns},
          {"replans_with_obstacles", r.replansWithObstacles},
          {"unsafe_by_prediction", r.unsafeByPrediction},
          {"shrunk_at_start", r.shrunkAtStart},
          {"inflation_growth_mps", r.inflationGrowthMps},
          {"inflation_margin_m", r.inflationMarginM},
          {"prediction_horizon_s", r.predictionHorizonS},
          {"max_obstacle_speed_mps", r.maxObstacleSpeedMps},
          {"prediction_error_m",
           {{"samples", e.samples}, {"mean", e.meanM}, {"p50", e.p50M}, {"p95", e.p95M}, {"max", e.maxM}}},
          {"wrong_fraction", e.shapeEscapeFraction()},
          {"centre_escapes", e.centreEscapes}};
}

SensedObstacles::SensedObstacles(std::vector<DynamicObstacle> truth, BodyShape shape,
                                 const SensedObstacleOptions& options, bool hasSensor,
                                 const std::optional<Bounds>& bounds)
    : truth_(std::move(truth)),
      shape_(std::move(shape)),
      options_(options),
      tracker_(trackerConfig(truth_, options, bounds)) {
  options_.validate();
  sensed_ = options_.motion == SensedObstacleOptions::Motion::Sensed ||
            (options_.motion == SensedObstacleOptions::Motion::Auto && hasSensor);
  if (sensed_ && !hasSensor) throw InputError("--sensed-motion", "sensed motion needs a sensor (--sensor)");
  tracker_.setTruth(truth_);
  truthChecker_ = std::make_unique<MovingObstacleFclChecker>(truth_, shape_);
  report_.motion = sensed_ ? "sensed" : "known";
  report_.obstacles = static_cast<int>(truth_.size());
  report_.inflationGrowthMps = options_.inflationGrowthMps;
  report_.inflationMarginM = options_.inflationMarginM;
  report_.predictionHorizonS = options_.predictionHorizonS;
  report_.maxObstacleSpeedMps = options_.maxObstacleSpeedMps;
}

SensedObstacles::~SensedObstacles() = default;

void SensedObstacles::attach(RangeSensor& sensor) const {
  sensor.addLabelledIntersector(
      MovingObstacleRays::intersector(std::make_shared<const MovingObstacleRays>(truth_)));
}

void SensedObstacles::onScan(const RangeScan& scan, double t) {
  report_.movingReturns += static_cast<long>(scan.movingHits.size());
  if (!sensed_) return;
  tracker_.update(scan, t);
  ++report_.scans;
}

std::vector<DynamicObstacle> SensedObstacles::forPlanning(double fromS, const Eigen::Vector3d& p, double r,
                                                          double marginM) {
  planned_ = sensed_ ? tracker_.predict(fromS, options_.predictionHorizonS) : truth_;
  if (!planned_.empty()) ++report_.replansWithObstacles;
  if (!sensed_) return planned_;
  const std::vector<ObstacleTrack>& tracks = tracker_.tracks();  // predict's order
  for (std::size_t i = 0; i < planned_.size() && i < tracks.size(); ++i) {
    DynamicObstacle& o = planned_[i];
    const double c = MovingObstacleSet({o}, shape_).clearance(p, r, fromS);
    if (c >= marginM) continue;
    // Shrinking every side by d raises the clearance by at least d (by exactly d off the
    // corners), so d = margin - c (+ a hair) clears the start, within the inflation added.
    const DynamicObstacle& bare = tracks[i].shape;
    double room = o.radius - bare.radius;
    if (o.shape == DynamicObstacle::Shape::Box) room = 0.5 * (o.size - bare.size).minCoeff();
    const double d = std::min(std::max(room, 0.0), marginM - c + 1e-3);
    o.radius -= d;
    o.height -= 2.0 * d;
    o.size.array() -= 2.0 * d;
    ++report_.shrunkAtStart;
  }
  return planned_;
}

bool SensedObstacles::remainingUnsafe(const PiecewiseTrajectory& trajectory, double t0, double fromT,
                                      double yaw) {
  if (planned_.empty() || trajectory.empty()) return false;
  // The tracks may have moved since the plan: check against their newest prediction.
  if (sensed_) planned_ = tracker_.predict(fromT, options_.predictionHorizonS, false);
  const MovingObstacleFclChecker checker(planned_, shape_);
  const double T = trajectory.duration();
  const double from = std::clamp(fromT - t0, 0.0, T), until = T + options_.predictionHorizonS;
  for (double u = from; u <= until + 1e-9; u += kCheckStepS) {
    const double s = std::min(u, T);  // past its end the trajectory holds its last pose
    BodyPose pose;
    const Eigen::Vector4d x = trajectory.evaluate(s, 0);
    pose.position = x.head<3>();
    pose.radius = x(3);
    pose.rotation = attitudeFromAcceleration(trajectory.evaluate(s, 2).head<3>(), yaw);
    if (checker.firstContact(pose, t0 + u)) {
      ++report_.unsafeByPrediction;
      return true;
    }
  }
  return false;
}

std::optional<TruthCollision> SensedObstacles::truthContact(double t, const Eigen::Vector3d& p,
                                                            const Eigen::Quaterniond& q,
                                                            double radius) const {
  BodyPose pose;
  pose.position = p;
  pose.rotation = q.toRotationMatrix();
  pose.radius = radius;
  const MovingObstacleFclChecker::Contact c = truthChecker_->firstContact(pose, t);
  if (!c) return std::nullopt;
  return TruthCollision{t, p, radius, c.payload};
}

SensedObstacleReport SensedObstacles::report() const {
  SensedObstacleReport r = report_;
  r.tracks = tracker_.tracksCreated();
  r.liveTracks = static_cast<int>(tracker_.tracks().size());
  r.errors = tracker_.errors();
  return r;
}

void setProblemMovingObstacles(PlanningProblem& problem, const std::vector<DynamicObstacle>& obstacles) {
  if (!problem.scene) return;
  auto scene = std::make_shared<Scene>(*problem.scene);
  scene->dynamicObstacles = obstacles;
  problem.scene = scene;
  BodyShape shape;
  if (problem.collision.checker) shape = problem.collision.checker->shape();
  problem.collision.moving =
      obstacles.empty() ? nullptr : std::make_shared<MovingObstacleSet>(obstacles, shape);
}

}  // namespace morphplan
