#pragma once
// Everything a front-end or the optimizer needs to know about one planning query: the scene,
// the robot, the shape mode, the limits, the collision models, the budget and the seed.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "collision/fcl_checker.h"
#include "collision/moving_obstacles.h"
#include "collision/shape_clearance.h"
#include "core/robot_model.h"
#include "core/scene.h"

namespace morphplan {

/** How the radius may vary. */
enum class RadiusMode {
  /** Radius is planned (the paper's shape-adaptive mode). */
  Adaptive,
  /** Held at r_max (the paper's Max-Size baseline). */
  MaxSize,
  /** Held at r_min (Min-Size baseline). */
  MinSize,
  /** Held at `fixedRadius` (post-grasp: the grasp radius). */
  Fixed,
};

/** "adaptive" | "max_size" | "min_size" | "fixed". */
RadiusMode parseRadiusMode(const std::string& name, const std::string& where);
const char* toString(RadiusMode mode);

/** Dynamic limits (paper Eq. 11-12). */
struct DynamicLimits {
  /** Speed bound v_max, m/s. */
  double maxVel = 2.0;
  /** Acceleration bound a_max, m/s^2. */
  double maxAcc = 3.0;
  /** Radius rate bound omega_max, m/s. */
  double maxRadiusRate = 0.3;
  /** Radius acceleration bound alpha_max, m/s^2. */
  double maxRadiusAcc = 1.0;
};

/** Wall times of building the collision models, s. */
struct CollisionBuildTimes {
  /** Distance field construction (eager part; lazy tiles add to DistanceField::buildTimeS). */
  double fieldS = 0.0;
  /** FCL octree (collision object) construction. */
  double fclTreeS = 0.0;
};

/** Collision models of one scene + body, built once and shared by every stage. */
struct CollisionModels {
  /** Signed distance field of the scene. */
  DistanceFieldPtr field;
  /** Body clearance over the field. */
  ShapeClearancePtr clearance;
  /** Exact checker (not thread-safe: one per thread if planning in parallel). */
  std::shared_ptr<FclCollisionChecker> checker;
  /** The scene's moving obstacles against the same body (time-indexed clearance); null when
   *  the scene has none. */
  MovingObstacleSetPtr moving;
  /** How long building each model took. */
  CollisionBuildTimes buildTimes;
};

/** One planning query. */
struct PlanningProblem {
  ScenePtr scene;
  RobotModelPtr robot;
  Eigen::Vector3d startPosition = Eigen::Vector3d::Zero();
  Eigen::Vector3d goalPosition = Eigen::Vector3d::Zero();
  Eigen::Vector3d startVelocity = Eigen::Vector3d::Zero();
  /** Start acceleration and jerk, m/s^2 and m/s^3: non-zero when a replan is stitched onto a
   *  trajectory in flight (the optimizer honours them; a front-end may use the acceleration). */
  Eigen::Vector3d startAcceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d startJerk = Eigen::Vector3d::Zero();
  /** Start radius rate, m/s (stitched replans). */
  double startRadiusRate = 0.0;
  /** Time of the start on the scene's clock, s: trajectory time t is scene time startTimeS + t,
   *  which is where the scene's moving obstacles are evaluated. */
  double startTimeS = 0.0;
  /** The start is a state in flight (set by pipeline/stitching.h applyStartState): the optimizer
   *  then holds the start jerk as well as p, v, a, and its limit gate leaves the start state
   *  untouched. Implied by a non-zero startAcceleration, startJerk or startRadiusRate. */
  bool stitchedStart = false;
  double startRadius = 0.211;
  double goalRadius = 0.211;
  RadiusMode radiusMode = RadiusMode::Adaptive;
  /** Radius held in RadiusMode::Fixed, m. */
  double fixedRadius = 0.211;
  DynamicLimits limits;
  /** D_margin: clearance every body point must keep, m. */
  double safetyMargin = 0.05;
  /** Payload in the collision model (post-grasp), if any. */
  std::optional<Payload> payload;
  BodySampling sampling;
  CollisionModels collision;
  /** Wall-clock budget of this stage, s. */
  double timeBudgetS = 1.0;
  std::uint64_t seed = 1;
  /** Radius bounds in force for the mode: [r_min, r_max] or a single value. */
  double lowerRadius() const;
  double upperRadius() const;
  /** Whether the start state (up to jerk, and the radius rate) is held exactly: stitchedStart,
   *  or a non-zero start acceleration, jerk or radius rate. A start with at most a velocity
   *  keeps the classic free-jerk head. */
  bool holdsStartState() const;
};

/** Builds the collision models for a scene and body (distance field saturating at
 *  maxDistance, FCL octree) and records their build times. `cacheDir`, when set, is the folder
 *  of the distance field cache (see collision/field_cache.h). */
CollisionModels buildCollisionModels(const Scene& scene, const BodyShape& shape, const BodySampling& sampling,
                                     double maxDistance = 2.0, EdtMethod method = EdtMethod::Separable,
                                     const std::optional<std::string>& cacheDir = std::nullopt);

}  // namespace morphplan
