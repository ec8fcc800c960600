#pragma once
// The robot as ROS users provide it: the URDF text on /robot_description plus morphplan's
// actuator YAML (~robot_config); without either, the shipped configs/robots/rr.*.
#include <ros/node_handle.h>

#include <string>

#include "core/robot_model.h"

namespace morphplan::rosio {

/** Loads the robot from /robot_description and `robotConfig`, or the default robot when neither
 *  is given; InputError naming the parameter when only one is given or the URDF is bad. */
RobotModelPtr loadRobotFromParams(const ros::NodeHandle& nh, const std::string& robotConfig);

}  // namespace morphplan::rosio
