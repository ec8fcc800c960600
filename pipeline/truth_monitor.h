#pragma once
// What really happened in a flight: every simulated pose checked against the TRUE scene (not
// the map the robot has built), by the exact FCL check of the body cylinder and the payload.
//
// Minimum clearance. The body's true clearance at a pose is ShapeClearance::evaluate (every
// sample point, no early exit) on the true scene's separable distance field, at the pose's full
// attitude, with the flat caps sampled (BodySampling::capRings = 2). Exact enough for a flight
// summary: the trilinear field crosses zero on the faces of the occupied voxels, up to
// kCornerRoundingVoxels (0.62 voxel) of outward rounding at convex corners (so it can only
// under-state the clearance there), and the 16 ring points leave a chord sag of
// r (1 - cos(pi / 16)) <= 4 mm at r_max (over-stating it by at most that). Where FCL reports a
// collision the clearance is taken as at most 0, so the two never disagree in sign. Values
// saturate at the field's maximum distance (2 m). FCL's own octree distance queries are not
// used (unreliable in FCL 0.7, see collision/fcl_checker.h).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>

#include "collision/fcl_checker.h"
#include "collision/shape_clearance.h"
#include "core/payload.h"
#include "core/robot_model.h"
#include "core/scene.h"

namespace morphplan {

/** A pose at which the body touched the true scene. */
struct TruthCollision {
  /** Simulated time, s. */
  double timeS = 0.0;
  /** Body position, world frame, m. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** Ring radius, m. */
  double radius = 0.0;
  /** True when the payload (not the cylinder) touched. */
  bool payload = false;
};

/** Exact FCL against the true scene at every simulation step, and the minimum true clearance. */
class TruthMonitor {
 public:
  /** Builds the FCL octree and the distance field of `truth` for the robot's body (height from
   *  `robot`) plus `payload` if given. Leaving the scene bounds counts as a collision, as in
   *  FclCollisionChecker. */
  TruthMonitor(ScenePtr truth, RobotModelPtr robot, std::optional<Payload> payload);

  /** Checks one simulated pose; returns the collision if any. Also tracks minimum clearance. */
  std::optional<TruthCollision> check(double timeS, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                      double radius);
  /** Minimum over the checked poses of the body's true clearance (see the file comment), m;
   *  +infinity before the first check. */
  double minimumClearanceM() const { return minClearance_; }
  /** Number of poses checked. */
  std::size_t checkedPoses() const { return checked_; }
  /** Number of checked poses that collided. */
  std::size_t collidingPoses() const { return colliding_; }
  /** The true clearance of one pose without recording it (see the file comment), m. */
  double clearance(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, double radius) const;

 private:
  ScenePtr truth_;
  RobotModelPtr robot_;
  std::unique_ptr<FclCollisionChecker> checker_;
  std::unique_ptr<ShapeClearance> clearance_;
  double minClearance_ = std::numeric_limits<double>::infinity();
  std::size_t checked_ = 0, colliding_ = 0;
};

}  // namespace morphplan
