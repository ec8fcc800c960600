#pragma once
// "Look where you go" (issue 16): the yaw schedule of a committed trajectory. The depth camera
// looks along body +x with an 87 deg field of view, so at yaw 0 a robot in front of a long wall
// sees one patch of it at a time while the optimistic guide routes through the unseen rest. The
// heading turns toward where the robot is going: the horizontal velocity of the trajectory,
// blended with a look-ahead point (the first point of the guide not known free, i.e. what must
// be seen next) that dominates when slow; with nothing to look at while slow it turns at a scan
// rate (a sweep that reveals the surroundings, as exploration planners do). The yaw rate and
// acceleration are limited to what the controllers track, and the profile starts from the yaw
// and yaw rate of the reference it replaces (continuous yaw and yaw rate at every commit).
//
// The body (a cylinder about its thrust axis) is symmetric under yaw, so the heading does not
// change its collision geometry: the flight loop uses the schedule only for such bodies (no
// payload, or a cylindrical one on the axis) and holds a constant yaw otherwise, which keeps
// the verifier and the truth monitor exact either way (docs/FLIGHT_LOOP.md, "Heading").
#include <Eigen/Core>
#include <optional>

#include "core/payload.h"
#include "core/trajectory.h"
#include "core/yaw_profile.h"

namespace morphplan {

/** Limits and gains of the heading schedule. */
struct HeadingOptions {
  /** Yaw rate and acceleration bounds, rad/s and rad/s^2 (well inside the yaw torque of the
   *  platform, so every controller tracks them). */
  double maxRate = 1.0, maxAcceleration = 2.0;
  /** Rate commanded per radian of heading error, 1/s. */
  double gain = 2.0;
  /** Speed at which the velocity direction weighs as much as the look-ahead direction, m/s. */
  double blendSpeed = 0.5;
  /** A look-ahead point nearer than this (horizontally) gives no direction, m. */
  double minLookAheadM = 0.3;
  /** Yaw rate of the sweep when slow with nothing to look at, rad/s. */
  double scanRate = 0.6;
  /** Step of the profile, s. */
  double stepS = 0.02;
  /** How long the schedule runs past the trajectory's end (where the position rests), s. */
  double tailS = 3.0;
};

/** The yaw profile along `trajectory` (its clock) from `start` (yaw and rate at t = startTime),
 *  looking at `lookAt` when slow. Deterministic; |rate| <= maxRate and |acceleration| <=
 *  maxAcceleration (a start rate above the bound is brought down at maxAcceleration); it ends
 *  at rest. */
YawProfile planHeading(const PiecewiseTrajectory& trajectory, const YawState& start, double startTime,
                       const std::optional<Eigen::Vector3d>& lookAt, const HeadingOptions& options = {});

/** True when the body's collision geometry does not change with yaw: no payload, or a
 *  cylindrical payload centred on the thrust axis. */
bool yawSymmetricBody(const std::optional<Payload>& payload);

}  // namespace morphplan
