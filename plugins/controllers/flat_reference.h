#pragma once
// Reference states for the controllers from the optimizer's trajectory: p, v, a, jerk and r, r'
// from the flat outputs, attitude and body rates from differential flatness (core/flatness.h),
// angular acceleration by a central difference of the flat body rates.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/trajectory.h"
#include "core/yaw_profile.h"

namespace morphplan {

/** One reference point. */
struct ReferencePoint {
  double t = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero(),
                  jerk = Eigen::Vector3d::Zero();
  double r = 0.0, rDot = 0.0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero(), omegaDot = Eigen::Vector3d::Zero();
};

/** Evaluates a trajectory as controller references (times clamped into [0, T]; after T the
 *  reference holds the final point at rest). */
class FlatReference {
 public:
  FlatReference() = default;
  explicit FlatReference(PiecewiseTrajectory trajectory, double yaw = 0.0);
  /** The heading along the trajectory (same clock); it may go on turning after the end, where
   *  the position holds (a scan from rest). */
  FlatReference(PiecewiseTrajectory trajectory, YawProfile yaw);
  /** The reference at time t. */
  ReferencePoint at(double t) const;
  /** Trajectory duration, s. */
  double duration() const { return trajectory_.duration(); }
  /** True when no trajectory is set. */
  bool empty() const { return trajectory_.empty(); }
  const PiecewiseTrajectory& trajectory() const { return trajectory_; }

 private:
  Eigen::Vector3d rates(double t) const;
  PiecewiseTrajectory trajectory_;
  YawProfile yaw_;
};

}  // namespace morphplan
