#pragma once
// morphplan_sim_node: the 6-DoF simulator and one controller, stepped in real time. It hovers at
// ~initial_position until a trajectory arrives on ~trajectory and ~radius, then tracks it from
// its current state; it publishes odometry at the control rate (100 Hz), the TF
// frame_id -> child_frame_id, and the joint states of `morph` and its mimics for
// robot_state_publisher.
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <trajectory_msgs/MultiDOFJointTrajectory.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plugins/api/controller.h"
#include "sim/quadrotor_simulator.h"

namespace morphplan::rosio {

/** The sim node's parameters (docs/ROS.md). */
struct SimNodeParams {
  std::string controller = "geometric", controllerParams, disturbances, robotConfig;
  std::string frameId = "world", childFrameId = "base_link";
  Eigen::Vector3d initialPosition = Eigen::Vector3d(0.0, 0.0, 1.0);
  std::uint64_t seed = 1;
};

/** Reads the private parameters; InputError naming the parameter on a bad one. */
SimNodeParams readSimParams(const ros::NodeHandle& pnh);

/** The sim node's state and callbacks. */
class SimNode {
 public:
  /** Builds robot, controller and simulator (InputError: the node cannot start). */
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, SimNodeParams params);

 private:
  void onTrajectory(const trajectory_msgs::MultiDOFJointTrajectory& msg);
  void onRadius(const trajectory_msgs::JointTrajectory& msg);
  /** Starts tracking when both halves of the same plan (same stamp) have arrived. */
  void tryStart();
  /** Resets the simulator clock to the reference's start, keeping the physical state. */
  void startReference(PiecewiseTrajectory reference, const ros::Time& stamp);
  void onTimer(const ros::WallTimerEvent& event);
  void controlStep();
  void publishState();

  SimNodeParams params_;
  RobotModelPtr robot_;
  ControllerPtr controller_;
  std::unique_ptr<QuadrotorSimulator> sim_;
  PiecewiseTrajectory reference_;
  /** ROS time of reference time 0, and the wall time at which the run started. */
  ros::Time referenceStamp_;
  ros::WallTime runStartWall_;
  Eigen::Vector4d thrusts_ = Eigen::Vector4d::Zero();
  std::optional<trajectory_msgs::MultiDOFJointTrajectory> pendingTrajectory_;
  std::optional<trajectory_msgs::JointTrajectory> pendingRadius_;
  ros::Subscriber trajectorySub_, radiusSub_;
  ros::Publisher odom_, joints_;
  tf2_ros::TransformBroadcaster tf_;
  ros::WallTimer timer_;
  std::vector<std::string> morphJoints_;
};

}  // namespace morphplan::rosio
