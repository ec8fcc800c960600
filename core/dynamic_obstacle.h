#pragma once
// An obstacle that moves through a scene: a box, cylinder or sphere whose centre follows a
// motion law of time. Planning in `plan` knows the motion from the scene; `fly` senses it.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace morphplan {

/** How a moving obstacle's centre moves with time t (s, from the start of the run). */
struct ObstacleMotion {
  /** ConstantVelocity: centre(t) = start + velocity t.
   *  Waypoints: linear between time-stamped points, held at the first before and the last after.
   *  Bounce: constant speed, reflecting specularly off the faces of an axis-aligned box. */
  enum class Kind { ConstantVelocity, Waypoints, Bounce };
  Kind kind = Kind::ConstantVelocity;
  /** Centre at t = 0 (ConstantVelocity, Bounce), m. */
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  /** Velocity (ConstantVelocity, Bounce: the initial velocity), m/s. */
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  /** Waypoints: strictly increasing times (s) and the centres at them (m). */
  std::vector<double> times;
  std::vector<Eigen::Vector3d> points;
  /** Bounce: the box the centre stays inside (the centre, not the whole shape), m. */
  Eigen::Vector3d boxMin = Eigen::Vector3d::Zero(), boxMax = Eigen::Vector3d::Zero();
};

/** One moving obstacle. */
struct DynamicObstacle {
  /** Box: `size` extents (axis-aligned, no rotation); cylinder: `radius`, `height`, vertical
   *  axis; sphere: `radius`. */
  enum class Shape { Box, Cylinder, Sphere };
  /** Name for messages and logs (`obstacle_<index>` when the scene gives none). */
  std::string name;
  Shape shape = Shape::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0.0, height = 0.0;
  ObstacleMotion motion;

  /** Centre at time t, m. */
  Eigen::Vector3d centreAt(double t) const;
  /** Velocity of the centre at time t, m/s (the right-hand derivative at waypoint times and
   *  bounces). */
  Eigen::Vector3d velocityAt(double t) const;
  /** An upper bound on the centre's speed over all time, m/s (for conservative time sweeps and
   *  admissible heuristics). */
  double maxSpeed() const;
  /** Radius of a sphere about the centre that contains the whole shape, m. */
  double boundingRadius() const;
  /** Throws InputError naming `where` plus the scene YAML key (`.radius_m`,
   *  `.motion.waypoints[i].t_s`, ...) on non-positive sizes, non-finite numbers, waypoint times
   *  that do not strictly increase, mismatched waypoint lists or a bounce box that is inverted
   *  or does not contain the start. */
  void validate(const std::string& where) const;
};

/** Parses "box" / "cylinder" / "sphere"; InputError naming `where` otherwise. */
DynamicObstacle::Shape parseDynamicObstacleShape(const std::string& name, const std::string& where);

}  // namespace morphplan
