#include "ros/plan_messages.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace morphplan::rosio {
namespace {

geometry_msgs::Vector3 vec(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

geometry_msgs::Quaternion quat(const Eigen::Vector4d& q) {  // q is (w, x, y, z)
  geometry_msgs::Quaternion m;
  m.w = q(0);
  m.x = q(1);
  m.y = q(2);
  m.z = q(3);
  return m;
}

// Metrics can be NaN (undefined for a plan); JSON has no NaN, so they become null as in the plan JSON.
nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}

}  // namespace

std::vector<FlatSample> planSamples(const PlanRecord& plan) {
  if (plan.trajectory.empty()) return {};
  return sampleTrajectory(plan.trajectory, kSamplePeriodS, plan.yaw);
}

nav_msgs::Path toPath(const std::vector<FlatSample>& samples, const std::string& frameId,
                      const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.frame_id = frameId;
  path.header.stamp = stamp;
  path.poses.reserve(samples.size());
  for (const FlatSample& s : samples) {
    geometry_msgs::PoseStamped pose;
    pose.header.frame_id = frameId;
    pose.header.stamp = stamp + ros::Duration(s.t);
    pose.pose.position.x = s.p.x();
    pose.pose.position.y = s.p.y();
    pose.pose.position.z = s.p.z();
    pose.pose.orientation = quat(s.q);
    path.poses.push_back(pose);
  }
  return path;
}

trajectory_msgs::MultiDOFJointTrajectory toTrajectory(const std::vector<FlatSample>& samples,
                                                      const std::string& frameId,
                                                      const std::string& childFrame, const ros::Time& stamp) {
  trajectory_msgs::MultiDOFJointTrajectory traj;
  traj.header.frame_id = frameId;
  traj.header.stamp = stamp;
  traj.joint_names.push_back(childFrame);
  traj.points.reserve(samples.size());
  for (const FlatSample& s : samples) {
    trajectory_msgs::MultiDOFJointTrajectoryPoint pt;
    geometry_msgs::Transform tf;
    tf.translation = vec(s.p);
    tf.rotation = quat(s.q);
    geometry_msgs::Twist vel, acc;
    vel.linear = vec(s.v);
    vel.angular = vec(s.omega);
    acc.linear = vec(s.a);
    pt.transforms.push_back(tf);
    pt.velocities.push_back(vel);
    pt.accelerations.push_back(acc);
    pt.time_from_start = ros::Duration(s.t);
    traj.points.push_back(pt);
  }
  return traj;
}

trajectory_msgs::JointTrajectory toRadiusTrajectory(const std::vector<FlatSample>& samples,
                                                    const std::string& frameId, const ros::Time& stamp) {
  trajectory_msgs::JointTrajectory traj;
  traj.header.frame_id = frameId;
  traj.header.stamp = stamp;
  traj.joint_names.push_back(kMorphJoint);
  traj.points.reserve(samples.size());
  for (const FlatSample& s : samples) {
    trajectory_msgs::JointTrajectoryPoint pt;
    pt.positions.push_back(s.r);
    pt.velocities.push_back(s.rDot);
    pt.accelerations.push_back(s.rDdot);
    pt.time_from_start = ros::Duration(s.t);
    traj.points.push_back(pt);
  }
  return traj;
}

std::string planSummaryJson(const PlanRecord& plan, int attempts, double wallTimeS) {
  nlohmann::json j;
  j["status"] = toString(plan.status);
  j["message"] = plan.message;
  j["scene"] = plan.sceneName;
  j["seed"] = plan.seed;
  j["radius_mode"] = plan.radiusMode;
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [key, value] : plan.metrics) metrics[key] = number(value);
  j["metrics"] = metrics;
  j["attempts"] = attempts;
  j["wall_time_s"] = number(wallTimeS);
  j["samples"] = plan.trajectory.empty() ? 0 : planSamples(plan).size();
  return j.dump();
}

std::string errorSummaryJson(const std::string& status, const std::string& message) {
  nlohmann::json j;
  j["status"] = status;
  j["message"] = message;
  return j.dump();
}

}  // namespace morphplan::rosio
