#pragma once
// A plan turned into the ROS messages the planner node publishes and `export --rosbag` writes:
// nav_msgs/Path, a 100 Hz MultiDOFJointTrajectory (pose, twist, acceleration), the radius as a
// JointTrajectory of the `morph` joint at the same times, and the plan summary JSON.
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <std_msgs/String.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <trajectory_msgs/MultiDOFJointTrajectory.h>

#include <string>
#include <vector>

#include "core/plan_record.h"

namespace morphplan::rosio {

/** Sample period of every published trajectory, s (the plan JSON's 100 Hz). */
constexpr double kSamplePeriodS = 0.01;

/** Name of the URDF's actuated radius joint; its value is the ring radius (configs/robots/rr.urdf). */
inline const char* const kMorphJoint = "morph";

/** The 100 Hz samples of a plan's trajectory, exactly as `morphplan plan` writes them. */
std::vector<FlatSample> planSamples(const PlanRecord& plan);

/** The samples as a path, stamped `stamp + t`. */
nav_msgs::Path toPath(const std::vector<FlatSample>& samples, const std::string& frameId,
                      const ros::Time& stamp);

/** The samples as a MultiDOFJointTrajectory of the body frame `childFrame`: transform = pose,
 *  velocity = (world linear velocity, body rates), acceleration = (world linear acceleration,
 *  zero angular). The header stamp is the trajectory's start time. */
trajectory_msgs::MultiDOFJointTrajectory toTrajectory(const std::vector<FlatSample>& samples,
                                                      const std::string& frameId,
                                                      const std::string& childFrame, const ros::Time& stamp);

/** The radius r, r_dot, r_ddot of the samples as a JointTrajectory of the `morph` joint. */
trajectory_msgs::JointTrajectory toRadiusTrajectory(const std::vector<FlatSample>& samples,
                                                    const std::string& frameId, const ros::Time& stamp);

/** The plan summary published on `~status`: status, message, metrics, attempts, wall time. */
std::string planSummaryJson(const PlanRecord& plan, int attempts, double wallTimeS);

/** The `~status` JSON for a request that could not be planned at all (bad goal, map, ...). */
std::string errorSummaryJson(const std::string& status, const std::string& message);

}  // namespace morphplan::rosio
