#pragma once
// Moving obstacles in the range sensor's truth (issue 17): a ray meets each DynamicObstacle
// (sphere, vertical cylinder, axis-aligned box) analytically, with the shape placed where its
// motion law puts it at the scan time. Plugged into RangeSensor::addLabelledIntersector, the
// nearest of the octree and the moving shapes wins and moving returns are labelled with the
// obstacle's index.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "core/dynamic_obstacle.h"
#include "sim/range_sensor.h"

namespace morphplan {

/** Where a line o + s d is inside a shape: s in [entry, exit] (d need not be unit; s is in
 *  units of |d|). */
struct RayInterval {
  /** First parameter inside the shape (may be negative: the origin is past the entry). */
  double entry = 0.0;
  /** Last parameter inside the shape. */
  double exit = 0.0;
};

/** The interval of the infinite line o + s d inside `obstacle`'s shape centred at `centre`
 *  (its motion is ignored), or nothing when the line misses it. */
std::optional<RayInterval> lineInterval(const DynamicObstacle& obstacle, const Eigen::Vector3d& centre,
                                        const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

/** Distance along the unit `direction` from `origin` to the obstacle's surface at time `timeS`,
 *  if within `maxRangeM`; 0 when the origin is inside the shape (as the octree cast does). */
std::optional<double> rayHitDistance(const DynamicObstacle& obstacle, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction, double maxRangeM, double timeS);

/** The moving obstacles as labelled ray geometry; the label is the obstacle's index. */
class MovingObstacleRays {
 public:
  /** The obstacles are copied; their order gives the labels. */
  explicit MovingObstacleRays(std::vector<DynamicObstacle> obstacles);

  /** The nearest hit among all obstacles at `timeS` within `maxRangeM`, labelled by index. */
  std::optional<LabelledRayHit> nearest(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                        double maxRangeM, double timeS) const;

  /** A callback for RangeSensor::addLabelledIntersector sharing this set. */
  static LabelledRayIntersector intersector(std::shared_ptr<const MovingObstacleRays> rays);

  /** The obstacles, in label order. */
  const std::vector<DynamicObstacle>& obstacles() const { return obstacles_; }

 private:
  std::vector<DynamicObstacle> obstacles_;
};

}  // namespace morphplan
