#pragma once
// Moving obstacles in the flight loop (issue 17 item 3). One object per flight owns:
//  - the sensor side: the scene's moving shapes as labelled ray geometry (they occlude and
//    return hits, sim/moving_obstacle_rays.h). Their returns go to RangeScan::movingHits, never
//    to the static insert: a moving obstacle leaves no ghost wall in the known map. Those rays
//    are not carved free either (KnownMap carves whole rays to max range only); the space in
//    front of a moving obstacle keeps what earlier scans (or the prior) said about it.
//  - the planner side: the obstacles the replanner plans against. Sensed motion: the tracks of
//    pipeline/obstacle_tracker.h, predicted with constant velocity from the commit time and
//    inflated by a radius that grows with the prediction time (inflation_growth_mps). Known
//    motion: the scene's true moving obstacles.
//  - the truth side: the body (and payload) against the TRUE moving shapes at every sim step
//    by FCL (collision/moving_obstacle_fcl.h); a contact ends the flight with `collision`.
//  - the report: fly.json's `sensed_obstacles` block.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "collision/body_shape.h"
#include "core/dynamic_obstacle.h"
#include "core/scene.h"
#include "core/trajectory.h"
#include "pipeline/obstacle_tracker.h"
#include "pipeline/truth_monitor.h"
#include "plugins/api/planning_problem.h"
#include "sim/range_sensor.h"

namespace morphplan {

class MovingObstacleFclChecker;

/** Settings of the moving-obstacle handling of one flight. */
struct SensedObstacleOptions {
  /** Where the replanner's obstacle motion comes from. Auto: sensed when the flight has a
   *  sensor, known otherwise. */
  enum class Motion { Auto, Sensed, Known } motion = Motion::Auto;
  /** Growth of a prediction's inflation radius with the prediction time, m/s (>= 0). */
  double inflationGrowthMps = 0.3;
  /** Inflation of a prediction at zero prediction time beyond the filter's 3 sigma, m (>= 0). */
  double inflationMarginM = 0.05;
  /** Length of the prediction from the commit time, s (> 0): the inflation is the one at its
   *  end, held over the whole plan (conservative over the horizon; beyond it the plan is
   *  trusted only because it is replanned at the replan rate and re-checked against every new
   *  prediction after each scan). */
  double predictionHorizonS = 0.5;
  /** The moving obstacles' speed bound the tracker may assume, m/s (> 0): it caps the
   *  inflation of young tracks whose velocity is not yet known (see ObstacleTrackerConfig). */
  double maxObstacleSpeedMps = 2.0;
  /** A track unseen for this long is dropped, s. The camera looks ahead: an obstacle that
   *  passes beside the robot leaves the view while it is still near, so a lost track is kept
   *  (its inflation growing) for a few seconds rather than forgotten. */
  double trackDropAfterS = 3.0;
  /** InputError naming the option when a value is out of range. */
  void validate() const;
};

/** Parses "sensed" / "known" (InputError naming `option` otherwise). */
SensedObstacleOptions::Motion parseObstacleMotion(const std::string& text, const std::string& option);

/** Prediction errors and tracks of one flight (fly.json `sensed_obstacles`). */
struct SensedObstacleReport {
  /** "sensed" or "known". */
  std::string motion;
  /** Moving obstacles in the true scene; tracks created; tracks live at the end. */
  int obstacles = 0, tracks = 0, liveTracks = 0;
  /** Scans whose moving returns were fused; moving returns kept out of the static map. */
  int scans = 0;
  long movingReturns = 0;
  /** The prediction errors (sensed motion; zero samples for known motion). */
  PredictionErrorStats errors;
  /** Replans that planned against at least one moving obstacle. */
  int replansWithObstacles = 0;
  /** Active trajectories found in contact with a new prediction (an `unsafe` replan). */
  int unsafeByPrediction = 0;
  /** Predictions shrunk so that the start kept its margin (see forPlanning). */
  int shrunkAtStart = 0;
  /** Settings in force. */
  double inflationGrowthMps = 0.0, inflationMarginM = 0.0, predictionHorizonS = 0.0,
         maxObstacleSpeedMps = 0.0;
};

/** The report as JSON (keys in CONTRACT.md / docs/FLIGHT_LOOP.md). */
nlohmann::json sensedObstacleJson(const SensedObstacleReport& report);

/** The moving-obstacle side of one flight (see the file comment). */
class SensedObstacles {
 public:
  /** @param truth the scene's moving obstacles (not empty); @param shape the body (payload
   *  included); @param hasSensor whether the flight scans (Auto motion picks from it);
   *  @param bounds the scene bounds, which every obstacle stays inside: the tracker reflects its
   *  tracks and predictions off them (ObstacleTrackerConfig::bounds). */
  SensedObstacles(std::vector<DynamicObstacle> truth, BodyShape shape, const SensedObstacleOptions& options,
                  bool hasSensor, const std::optional<Bounds>& bounds = std::nullopt);
  ~SensedObstacles();
  SensedObstacles(const SensedObstacles&) = delete;
  SensedObstacles& operator=(const SensedObstacles&) = delete;

  /** True when the replanner uses the tracker's predictions (false: the true motion). */
  bool sensed() const { return sensed_; }
  /** Makes the sensor see the moving shapes (labelled returns). */
  void attach(RangeSensor& sensor) const;
  /** Fuses one scan's moving returns at simulated time `t` (sensed motion only). */
  void onScan(const RangeScan& scan, double t);
  /** The obstacles to plan against from scene time `fromS` (the commit time), for a plan that
   *  starts with the body at (p, r). A sensed prediction whose inflation reaches the start is
   *  shrunk (never below the tracked shape itself) until the start keeps `marginM` from it: the
   *  robot is known to be there, and a start inside an inflated shape would leave no plan at all,
   *  not even the one that flees from it. */
  std::vector<DynamicObstacle> forPlanning(double fromS, const Eigen::Vector3d& p, double r, double marginM);
  /** Whether `trajectory` (on the sim clock from t0) from time `fromT` to its end, and its last
   *  pose held for the prediction horizon after, touches the current plan obstacles. */
  bool remainingUnsafe(const PiecewiseTrajectory& trajectory, double t0, double fromT, double yaw);
  /** The contact of the body at (p, q, radius) with the TRUE moving shapes at time t, if any. */
  std::optional<TruthCollision> truthContact(double t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                             double radius) const;
  /** The report so far. */
  SensedObstacleReport report() const;
  /** The tracker (sensed motion). */
  const ObstacleTracker& tracker() const { return tracker_; }

 private:
  std::vector<DynamicObstacle> truth_;
  BodyShape shape_;
  SensedObstacleOptions options_;
  bool sensed_ = true;
  ObstacleTracker tracker_;
  std::unique_ptr<MovingObstacleFclChecker> truthChecker_;
  /** The last obstacles handed to the planner (what remainingUnsafe checks against). */
  std::vector<DynamicObstacle> planned_;
  SensedObstacleReport report_;
};

/** Puts `obstacles` into the problem: a scene copy whose dynamicObstacles they are (verification)
 *  and collision.moving over them for the problem's body (front-end and optimizer). */
void setProblemMovingObstacles(PlanningProblem& problem, const std::vector<DynamicObstacle>& obstacles);

}  // namespace morphplan
