#include "ros/sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/JointState.h>

#include <cmath>

#include "core/errors.h"
#include "core/flatness.h"
#include "core/params.h"
#include "pipeline/builtin_plugins.h"
#include "ros/reference_messages.h"
#include "ros/robot_description.h"
#include "sim/disturbances.h"

namespace morphplan::rosio {
namespace {

// Long enough that a hover never runs out; the controllers clamp at the reference's end anyway.
constexpr double kHoverDurationS = 1.0e6;
// A late timer tick catches up at most this many control steps, so a stalled machine slows the
// simulation down instead of freezing it in a backlog.
constexpr int kMaxCatchUpSteps = 10;

}  // namespace

SimNodeParams readSimParams(const ros::NodeHandle& pnh) {
  SimNodeParams p;
  pnh.getParam("controller", p.controller);
  pnh.getParam("controller_params", p.controllerParams);
  pnh.getParam("disturbances", p.disturbances);
  pnh.getParam("robot_config", p.robotConfig);
  pnh.getParam("frame_id", p.frameId);
  pnh.getParam("child_frame_id", p.childFrameId);
  std::vector<double> v;
  if (pnh.getParam("initial_position", v)) {
    if (v.size() != 3) throw InputError("~initial_position", "expected a list of three numbers");
    p.initialPosition = Eigen::Vector3d(v[0], v[1], v[2]);
    if (!p.initialPosition.allFinite()) throw InputError("~initial_position", "non-finite");
  }
  int seed = 1;
  if (pnh.getParam("seed", seed)) {
    if (seed < 0) throw InputError("~seed", "must be >= 0");
    p.seed = static_cast<std::uint64_t>(seed);
  }
  return p;
}

SimNode::SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, SimNodeParams params)
    : params_(std::move(params)), robot_(loadRobotFromParams(nh, params_.robotConfig)) {
  const PluginRegistry registry = makeBuiltinRegistry();
  if (params_.controllerParams.empty())
    controller_ = registry.makeController(params_.controller, Params("~controller " + params_.controller));
  else
    controller_ = registry.makeController(
        params_.controller, Params(loadYamlFile(params_.controllerParams), params_.controllerParams));
  DisturbanceSettings dist;
  if (!params_.disturbances.empty()) dist = loadDisturbances(params_.disturbances);
  sim_ = std::make_unique<QuadrotorSimulator>(robot_, dist, 0.001, params_.seed);
  morphJoints_ = {"morph", "morph_2", "morph_3", "morph_4"};

  // Hover at the initial position with the rotors already carrying the weight.
  VehicleState s0;
  s0.p = params_.initialPosition;
  const double r0 = robot_->maxRadius();
  sim_->reset(s0, r0, Eigen::Vector4d::Zero());
  const MassProperties mp = sim_->massProperties();
  Eigen::Vector4d w(mp.mass * kGravity, 0.0, 0.0, 0.0);
  thrusts_ = robot_->allocation(r0, mp.com).inverse() * w;
  sim_->reset(s0, r0, thrusts_);
  startReference(hoverReference(params_.initialPosition, r0, kHoverDurationS), ros::Time::now());

  odom_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
  joints_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  trajectorySub_ = pnh.subscribe("trajectory", 1, &SimNode::onTrajectory, this);
  radiusSub_ = pnh.subscribe("radius", 1, &SimNode::onRadius, this);
  timer_ = nh.createWallTimer(ros::WallDuration(controller_->period()), &SimNode::onTimer, this);
}

void SimNode::onTrajectory(const trajectory_msgs::MultiDOFJointTrajectory& msg) {
  pendingTrajectory_ = msg;
  tryStart();
}

void SimNode::onRadius(const trajectory_msgs::JointTrajectory& msg) {
  pendingRadius_ = msg;
  tryStart();
}

void SimNode::tryStart() {
  if (!pendingTrajectory_ || !pendingRadius_) return;
  if (pendingTrajectory_->header.stamp != pendingRadius_->header.stamp) return;  // wait for the other half
  try {
    startReference(referenceFromMessages(*pendingTrajectory_, *pendingRadius_, "~trajectory"),
                   pendingTrajectory_->header.stamp);
    ROS_INFO_STREAM("morphplan_sim: tracking a " << reference_.duration() << " s trajectory");
  } catch (const InputError& e) {
    ROS_ERROR_STREAM("morphplan_sim: " << e.what());
  }
  pendingTrajectory_.reset();
  pendingRadius_.reset();
}

void SimNode::startReference(PiecewiseTrajectory reference, const ros::Time& stamp) {
  reference_ = std::move(reference);
  referenceStamp_ = stamp;
  // Reference time 0 is `stamp`; the run starts late by however long the message took.
  runStartWall_ = ros::WallTime::now() - ros::WallDuration(std::max(0.0, (ros::Time::now() - stamp).toSec()));
  const VehicleState state = sim_->state();
  sim_->reset(state, sim_->radius(), sim_->rotorThrusts());
  controller_->reset(robot_, sim_->controllerPayload(), reference_);
}

void SimNode::controlStep() {
  const ControllerInput in = sim_->measure();
  const Eigen::Vector4d u = controller_->computeThrusts(in);
  if (u.allFinite()) thrusts_ = u;  // a failed solve keeps the last command rather than NaN rotors
  sim_->setRotorCommand(thrusts_);
  const int substeps = std::max(1, static_cast<int>(std::lround(controller_->period() / sim_->dt())));
  const double T = reference_.duration();
  for (int j = 0; j < substeps; ++j) {
    sim_->setRadiusReference(reference_.evaluate(std::min(T, sim_->time()), 0)(3));
    sim_->step();
  }
}

void SimNode::onTimer(const ros::WallTimerEvent&) {
  const double due = (ros::WallTime::now() - runStartWall_).toSec();
  // One state message per control step, so odometry is at the control rate in simulated time
  // even when a late tick runs several steps.
  for (int k = 0; k < kMaxCatchUpSteps && sim_->time() + 0.5 * controller_->period() < due; ++k) {
    controlStep();
    publishState();
  }
}

void SimNode::publishState() {
  const VehicleState& s = sim_->state();
  const ros::Time stamp = referenceStamp_ + ros::Duration(sim_->time());
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = params_.frameId;
  odom.child_frame_id = params_.childFrameId;
  odom.pose.pose.position.x = s.p.x();
  odom.pose.pose.position.y = s.p.y();
  odom.pose.pose.position.z = s.p.z();
  odom.pose.pose.orientation.w = s.q.w();
  odom.pose.pose.orientation.x = s.q.x();
  odom.pose.pose.orientation.y = s.q.y();
  odom.pose.pose.orientation.z = s.q.z();
  // nav_msgs/Odometry's twist is in the child frame.
  const Eigen::Vector3d vBody = s.q.conjugate() * s.v;
  odom.twist.twist.linear.x = vBody.x();
  odom.twist.twist.linear.y = vBody.y();
  odom.twist.twist.linear.z = vBody.z();
  odom.twist.twist.angular.x = s.omega.x();
  odom.twist.twist.angular.y = s.omega.y();
  odom.twist.twist.angular.z = s.omega.z();
  odom_.publish(odom);

  geometry_msgs::TransformStamped tf;
  tf.header = odom.header;
  tf.child_frame_id = params_.childFrameId;
  tf.transform.translation.x = s.p.x();
  tf.transform.translation.y = s.p.y();
  tf.transform.translation.z = s.p.z();
  tf.transform.rotation = odom.pose.pose.orientation;
  tf_.sendTransform(tf);

  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  joints.name = morphJoints_;
  joints.position.assign(morphJoints_.size(), sim_->radius());
  joints_.publish(joints);
}

}  // namespace morphplan::rosio
