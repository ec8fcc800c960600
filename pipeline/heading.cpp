#include "pipeline/heading.h"

#include <algorithm>
#include <cmath>

namespace morphplan {
namespace {

/** The rate to command for a heading error: proportional, capped, and slow enough near the
 *  target to stop there at the acceleration bound (no overshoot from the cap). */
double rateFor(double error, const HeadingOptions& o) {
  const double brake = std::sqrt(2.0 * o.maxAcceleration * std::abs(error));
  const double rate = std::min({o.gain * std::abs(error), o.maxRate, brake});
  return std::copysign(rate, error);
}

}  // namespace

YawProfile planHeading(const PiecewiseTrajectory& trajectory, const YawState& start, double startTime,
                       const std::optional<Eigen::Vector3d>& lookAt, const HeadingOptions& o) {
  YawProfile profile(start.yaw, start.rate, startTime);
  double yaw = start.yaw, rate = start.rate;
  const double T = trajectory.empty() ? 0.0 : trajectory.duration();
  const int steps = static_cast<int>(std::ceil((std::max(T - startTime, 0.0) + o.tailS) / o.stepS));
  const double scanDirection = start.rate < 0.0 ? -1.0 : 1.0;
  for (int i = 0; i < steps; ++i) {
    const double at = startTime + i * o.stepS, u = std::clamp(at, 0.0, T);
    Eigen::Vector2d direction = Eigen::Vector2d::Zero();
    if (!trajectory.empty()) {
      if (at <= T) direction = trajectory.evaluate(u, 1).head<2>() / o.blendSpeed;
      if (lookAt) {
        const Eigen::Vector2d d = lookAt->head<2>() - trajectory.evaluate(u, 0).head<2>();
        if (d.norm() >= o.minLookAheadM) direction += d.normalized();
      }
    }
    double wanted;
    if (direction.norm() > 0.1) {
      wanted = rateFor(wrapAngle(std::atan2(direction.y(), direction.x()) - yaw), o);
    } else {
      wanted = scanDirection * std::min(o.scanRate, o.maxRate);
    }
    const double acc = std::clamp((wanted - rate) / o.stepS, -o.maxAcceleration, o.maxAcceleration);
    profile.append(o.stepS, acc);
    yaw += rate * o.stepS + 0.5 * acc * o.stepS * o.stepS;
    rate += acc * o.stepS;
  }
  profile.brakeToRest(o.maxAcceleration);
  return profile;
}

bool yawSymmetricBody(const std::optional<Payload>& payload) {
  return !payload || (payload->shape == Payload::Shape::Cylinder && payload->offset.head<2>().norm() < 1e-12);
}

}  // namespace morphplan
