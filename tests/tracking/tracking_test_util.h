#pragma once
// A fixed depth camera watching moving obstacles in empty space (the tracker tests' world).
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/obstacle_tracker.h"
#include "sim/moving_obstacle_rays.h"
#include "sim/range_sensor.h"
#include "sim/range_sensor_config.h"

namespace morphplan::test {

/** The shipped depth camera (80 x 53 rays, 15 Hz, 2 cm noise, 2 % dropout). */
inline RangeSensorConfig shippedCamera() {
  return loadRangeSensorConfig(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/sensors/depth_camera.yaml");
}

/** A sphere of radius `r` moving with constant velocity. */
inline DynamicObstacle movingSphere(const Eigen::Vector3d& start, const Eigen::Vector3d& v, double r = 0.4) {
  DynamicObstacle o;
  o.shape = DynamicObstacle::Shape::Sphere;
  o.radius = r;
  o.motion.start = start;
  o.motion.velocity = v;
  return o;
}

/** A camera at `origin` looking along +x in empty space, seeing `obstacles`. */
struct Watcher {
  Watcher(const std::vector<DynamicObstacle>& obstacles, std::uint64_t seed,
          const RangeSensorConfig& config = shippedCamera())
      : sensor(config, std::make_shared<const octomap::OcTree>(0.1), seed) {
    sensor.addLabelledIntersector(
        MovingObstacleRays::intersector(std::make_shared<const MovingObstacleRays>(obstacles)));
  }
  /** The scan at time t from the body at the origin, level. */
  RangeScan scan(double t) const {
    return sensor.scan(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Quaterniond::Identity(), t);
  }
  RangeSensor sensor;
};

/** Tracker settings whose shape templates are the obstacles' (labels = indices). */
inline ObstacleTrackerConfig trackerFor(const std::vector<DynamicObstacle>& obstacles) {
  ObstacleTrackerConfig c;
  c.shapes = obstacles;
  return c;
}

}  // namespace morphplan::test
