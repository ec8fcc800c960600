#include "plugins/controllers/flat_reference.h"

#include <algorithm>

#include "core/flatness.h"

namespace morphplan {

FlatReference::FlatReference(PiecewiseTrajectory trajectory, double yaw)
    : trajectory_(std::move(trajectory)), yaw_(yaw) {}

FlatReference::FlatReference(PiecewiseTrajectory trajectory, YawProfile yaw)
    : trajectory_(std::move(trajectory)), yaw_(std::move(yaw)) {}

Eigen::Vector3d FlatReference::rates(double t) const {
  const YawState y = yaw_.at(t);
  if (t > trajectory_.duration())
    return bodyRatesFromJerk(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), y.yaw, y.rate);
  const double tc = std::clamp(t, 0.0, trajectory_.duration());
  const Eigen::Vector3d a = trajectory_.evaluate(tc, 2).head<3>();
  const Eigen::Vector3d j = trajectory_.evaluate(tc, 3).head<3>();
  return bodyRatesFromJerk(a, j, y.yaw, y.rate);
}

ReferencePoint FlatReference::at(double t) const {
  ReferencePoint ref;
  ref.t = t;
  if (trajectory_.empty()) return ref;
  const double T = trajectory_.duration();
  const bool after = t > T;
  const double tc = std::clamp(t, 0.0, T);
  const Eigen::Vector4d s0 = trajectory_.evaluate(tc, 0);
  ref.p = s0.head<3>();
  ref.r = s0(3);
  if (!after) {
    const Eigen::Vector4d s1 = trajectory_.evaluate(tc, 1), s2 = trajectory_.evaluate(tc, 2),
                          s3 = trajectory_.evaluate(tc, 3);
    ref.v = s1.head<3>();
    ref.rDot = s1(3);
    ref.a = s2.head<3>();
    ref.jerk = s3.head<3>();
  }
  const YawState y = yaw_.at(t);
  ref.R = attitudeFromAcceleration(ref.a, y.yaw);
  ref.q = Eigen::Quaterniond(ref.R).normalized();
  // After the end the position rests but the heading may still turn (a scan from rest).
  ref.omega = bodyRatesFromJerk(ref.a, ref.jerk, y.yaw, y.rate);
  const double h = 1e-3;
  const double lo = after ? t - h : std::max(0.0, tc - h), hi = after ? t + h : std::min(T, tc + h);
  if (hi > lo) ref.omegaDot = (rates(hi) - rates(lo)) / (hi - lo);
  return ref;
}

}  // namespace morphplan
