#include "pipeline/pose_check.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>

#include "collision/fcl_checker.h"
#include "collision/shape_clearance.h"
#include "core/errors.h"

namespace morphplan {

void validatePoseQuery(const PoseQuery& q, const RobotModel& robot) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(q.position[i])) throw InputError("--position", "values must be finite");
  for (const auto& [value, name] : {std::pair{q.radius, "--radius"}, std::pair{q.rollDeg, "--roll"},
                                    std::pair{q.pitchDeg, "--pitch"}, std::pair{q.yawDeg, "--yaw"}})
    if (!std::isfinite(value)) throw InputError(name, "must be a finite number");
  if (q.radius < robot.minRadius() - 1e-12 || q.radius > robot.maxRadius() + 1e-12) {
    char range[96];
    std::snprintf(range, sizeof(range), "must lie in [%g, %g] m, got %g", robot.minRadius(),
                  robot.maxRadius(), q.radius);
    throw InputError("--radius", range);
  }
  BodyShape shape;
  shape.height = robot.height();
  shape.sample(q.sampling);  // throws on a bad sampling
}

PoseCheckResult checkPose(const Scene& scene, const RobotModel& robot, const PoseQuery& q) {
  validatePoseQuery(q, robot);
  const Eigen::Vector3d& p = q.position;
  if (!scene.bounds.contains(p)) throw InputError("--position", "lies outside the scene bounds");
  BodyShape shape;
  shape.height = robot.height();
  if (q.payload) shape.payload = scene.payload ? *scene.payload : Payload{};
  constexpr double kDeg = M_PI / 180.0;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(q.yawDeg * kDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(q.pitchDeg * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(q.rollDeg * kDeg, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();

  // Only voxels within maxDistance of the body can change its clearance (farther ones are
  // saturated), so a field over the pose's neighbourhood gives the same value as the whole
  // scene's field (same global voxel grid) at a fraction of the cost on large maps.
  constexpr double kMaxDistance = 2.0;
  double bodyRadius = std::hypot(q.radius, 0.5 * shape.height);
  if (shape.payload)
    bodyRadius = std::max(bodyRadius, shape.payload->offset.norm() + 0.5 * shape.payload->size.norm());
  const double reach = bodyRadius + kMaxDistance + 2.0 * scene.resolution;
  Bounds local;
  local.min = p.array() - reach;
  local.max = p.array() + reach;
  local.min = local.min.cwiseMax(scene.bounds.min);
  local.max = local.max.cwiseMin(scene.bounds.max);
  const bool overlaps = (local.max.array() > local.min.array()).all();
  const DistanceFieldPtr field =
      overlaps ? std::make_shared<const DistanceField>(*scene.octree, local, scene.resolution, kMaxDistance)
               : DistanceField::fromScene(scene, kMaxDistance);
  ShapeClearance clearance(field, shape, q.sampling);
  clearance.setSkipMargin(std::numeric_limits<double>::infinity());  // report the exact value
  PoseCheckResult out;
  out.clearance = clearance.evaluate(p, q.radius, R).clearance;
  out.samplePoints = clearance.samples().size();
  out.payload = shape.payload.has_value();
  const FclCollisionChecker checker(scene, shape);
  BodyPose pose;
  pose.position = p;
  pose.radius = q.radius;
  pose.rotation = R;
  out.collision = checker.inCollision(pose);
  out.insideBounds = scene.bounds.contains(p - Eigen::Vector3d::Constant(bodyRadius)) &&
                     scene.bounds.contains(p + Eigen::Vector3d::Constant(bodyRadius));
  return out;
}

}  // namespace morphplan
