#pragma once
// The reverse of plan_messages.h for the simulator node: a 100 Hz MultiDOFJointTrajectory plus
// its radius JointTrajectory back into the piecewise quintic the controllers track.
#include <trajectory_msgs/JointTrajectory.h>
#include <trajectory_msgs/MultiDOFJointTrajectory.h>

#include <string>

#include "core/trajectory.h"

namespace morphplan::rosio {

/** One quintic Hermite piece per sample interval, matching position, velocity and acceleration
 *  (x, y, z from the transforms and twists, r from the radius joint) at both ends, so a sampled
 *  quintic is reproduced exactly within each of its pieces. InputError naming `where` when the
 *  two messages differ in length or times, hold fewer than two points, or miss fields. */
PiecewiseTrajectory referenceFromMessages(const trajectory_msgs::MultiDOFJointTrajectory& trajectory,
                                          const trajectory_msgs::JointTrajectory& radius,
                                          const std::string& where);

/** A constant reference at `position` and `radius`, `durationS` long (hover). */
PiecewiseTrajectory hoverReference(const Eigen::Vector3d& position, double radius, double durationS);

}  // namespace morphplan::rosio
