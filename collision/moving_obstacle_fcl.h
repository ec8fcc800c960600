#pragma once
// Exact yes/no contact of the full body (cylinder + payload) with the scene's moving obstacles
// at one instant, by FCL (fcl::Sphere/Box/Cylinder placed at DynamicObstacle::centreAt(t)).
// The verifier's `moving_obstacles` check and the bench's independent re-check use it; the
// analytic clearance the planners use is collision/moving_obstacles.h.
#include <memory>
#include <vector>

#include "collision/body_shape.h"
#include "collision/fcl_checker.h"
#include "core/dynamic_obstacle.h"

namespace morphplan {

/** FCL checker of a body against moving shapes. Thread-compatible: one instance per thread. */
class MovingObstacleFclChecker {
 public:
  /** Which obstacle a contact is with, and which part of the body touched it. */
  struct Contact {
    /** Index into obstacles(), -1 when free. */
    int obstacle = -1;
    /** True when the payload touches (it is checked before the cylinder). */
    bool payload = false;
    /** True when there is a contact. */
    explicit operator bool() const { return obstacle >= 0; }
  };

  /** @param obstacles the moving shapes (validated); @param shape the body, payload included. */
  MovingObstacleFclChecker(std::vector<DynamicObstacle> obstacles, BodyShape shape);
  ~MovingObstacleFclChecker();
  MovingObstacleFclChecker(const MovingObstacleFclChecker&) = delete;
  MovingObstacleFclChecker& operator=(const MovingObstacleFclChecker&) = delete;

  /** The first obstacle (in order) the body at `pose` touches when every obstacle is at scene
   *  time `t` and grown by `inflation` m on every side (sphere and cylinder radius, cylinder
   *  height and box sides: a superset of the set within `inflation` of the shape). A pose with
   *  a non-finite entry or a radius <= 0 touches obstacle 0 (never silently free). */
  Contact firstContact(const BodyPose& pose, double t, double inflation = 0.0) const;
  /** Largest maxSpeed() of the obstacles, m/s (0 without obstacles). */
  double maxObstacleSpeed() const;
  /** The obstacles checked. */
  const std::vector<DynamicObstacle>& obstacles() const;
  /** FCL narrow-phase queries made so far (after the bounding-sphere test). */
  std::size_t queries() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphplan
