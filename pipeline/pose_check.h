#pragma once
// One body pose checked two ways: the sampled-point clearance (distance field) and the exact FCL
// verdict. Shared by `morphplan check` and the Python module's `check`, so both give the same
// numbers and the same error messages.
#include <Eigen/Core>
#include <cstddef>

#include "collision/body_shape.h"
#include "core/robot_model.h"
#include "core/scene.h"

namespace morphplan {

/** A pose to check; angles in degrees, R = Rz(yaw) Ry(pitch) Rx(roll). */
struct PoseQuery {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** Ring radius, m; must lie in the robot's limits. */
  double radius = 0.211;
  /** Include the payload (the scene's, else the default box). */
  bool payload = false;
  double rollDeg = 0.0, pitchDeg = 0.0, yawDeg = 0.0;
  BodySampling sampling;
};

/** The two answers for one pose. */
struct PoseCheckResult {
  /** Exact minimum signed distance over the sample points (no early exit), m. */
  double clearance = 0.0;
  /** Sample points of the body model (cylinder + payload). */
  std::size_t samplePoints = 0;
  /** Whether the payload was part of the body. */
  bool payload = false;
  /** Whether the body's bounding sphere stays inside the scene bounds. */
  bool insideBounds = true;
  /** The exact FCL verdict (leaving the bounds counts as a collision). */
  bool collision = false;
};

/** Validates what can be checked without the scene (finite numbers, radius within the robot's
 *  limits, a usable sampling); InputError naming the CLI option (--radius, --roll, ...). */
void validatePoseQuery(const PoseQuery& query, const RobotModel& robot);

/** Validates the query against the scene too (position inside the bounds) and checks it. The
 *  clearance comes from a field over the pose's neighbourhood, equal to the whole scene's field
 *  there, so a large map costs no more than a small one. */
PoseCheckResult checkPose(const Scene& scene, const RobotModel& robot, const PoseQuery& query);

}  // namespace morphplan
