#include "ros/planner_node.h"

#include "core/errors.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "ros/cloud_map.h"
#include "ros/plan_messages.h"
#include "ros/robot_description.h"

namespace morphplan::rosio {
namespace {

std::optional<Eigen::Vector3d> vectorParam(const ros::NodeHandle& pnh, const std::string& key) {
  std::vector<double> v;
  if (!pnh.getParam(key, v)) return std::nullopt;
  if (v.size() != 3) throw InputError("~" + key, "expected a list of three numbers");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

PlannerNodeParams readPlannerParams(const ros::NodeHandle& pnh) {
  PlannerNodeParams p;
  if (!pnh.getParam("pipeline", p.pipeline)) throw InputError("~pipeline", "missing (pipeline YAML path)");
  pnh.getParam("map", p.map);
  pnh.getParam("cloud_topic", p.cloudTopic);
  if (p.map.empty() == p.cloudTopic.empty())
    throw InputError("~map", "give exactly one of ~map and ~cloud_topic");
  pnh.getParam("robot_config", p.robotConfig);
  pnh.getParam("frame_id", p.frameId);
  pnh.getParam("child_frame_id", p.childFrameId);
  pnh.getParam("cloud_resolution", p.cloudResolution);
  const auto lo = vectorParam(pnh, "bounds_min"), hi = vectorParam(pnh, "bounds_max");
  if (lo.has_value() != hi.has_value())
    throw InputError("~bounds_min", "~bounds_min and ~bounds_max go together");
  if (lo) {
    if (!((*hi - *lo).array() > 0.0).all()) throw InputError("~bounds_max", "must exceed ~bounds_min");
    p.cloudBounds = Bounds{*lo, *hi};
  }
  double z = 0.0;
  if (pnh.getParam("goal_z", z)) p.goalZ = z;
  int seed = 0;
  if (pnh.getParam("seed", seed)) {
    if (seed < 0) throw InputError("~seed", "must be >= 0");
    p.seed = static_cast<std::uint64_t>(seed);
  }
  return p;
}

PlannerNode::PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, PlannerNodeParams params)
    : params_(std::move(params)),
      pipeline_(loadPipeline(params_.pipeline)),
      robot_(loadRobotFromParams(nh, params_.robotConfig)),
      registry_(makeBuiltinRegistry()) {
  loadPipelinePlugins(pipeline_, registry_);
  markerOptions_.rMin = robot_->minRadius();
  markerOptions_.rMax = robot_->maxRadius();
  // Latched, so RViz or a late subscriber sees the last plan and the last status.
  path_ = pnh.advertise<nav_msgs::Path>("path", 1, true);
  trajectory_ = pnh.advertise<trajectory_msgs::MultiDOFJointTrajectory>("trajectory", 1, true);
  radius_ = pnh.advertise<trajectory_msgs::JointTrajectory>("radius", 1, true);
  markers_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  status_ = pnh.advertise<std_msgs::String>("status", 10, true);
  mapCloud_ = pnh.advertise<sensor_msgs::PointCloud2>("map_cloud", 1, true);
  if (!params_.map.empty()) {
    try {
      setMap(loadScene(params_.map));
    } catch (const InputError& e) {
      publishError("map_error", e.what());
    }
  } else {
    cloudSub_ = nh.subscribe(params_.cloudTopic, 1, &PlannerNode::onCloud, this);
  }
  goalSub_ = nh.subscribe("/move_base_simple/goal", 1, &PlannerNode::onGoal, this);
  odomSub_ = pnh.subscribe("odom", 1, &PlannerNode::onOdom, this);
  planService_ = pnh.advertiseService("plan", &PlannerNode::onPlanService, this);
}

void PlannerNode::setMap(ScenePtr scene) {
  // The collision models depend on the map, body and pipeline only, so they are built here and
  // not per request (on geb079 the distance field costs more than the plan); the placeholder
  // endpoints are replaced by every request.
  QueryOverrides overrides;
  overrides.start = overrides.goal = 0.5 * (scene->bounds.min + scene->bounds.max);
  overrides.seed = params_.seed;
  problem_.reset();
  problem_ = makePlanningProblem(scene, robot_, pipeline_, overrides);
  scene_ = std::move(scene);
  mapCloud_.publish(sceneToCloud(*scene_, params_.frameId, ros::Time::now()));
  ROS_INFO_STREAM("morphplan: map " << scene_->name << " (" << scene_->occupiedLeafCount()
                                    << " occupied leaves)");
}

void PlannerNode::publishError(const std::string& status, const std::string& message) {
  ROS_ERROR_STREAM("morphplan: " << status << ": " << message);
  std_msgs::String msg;
  msg.data = errorSummaryJson(status, message);
  status_.publish(msg);
}

void PlannerNode::onOdom(const nav_msgs::Odometry& odom) {
  const auto& p = odom.pose.pose.position;
  odomPosition_ = Eigen::Vector3d(p.x, p.y, p.z);
}

void PlannerNode::onCloud(const sensor_msgs::PointCloud2& cloud) {
  try {
    if (!cloud.header.frame_id.empty() && cloud.header.frame_id != params_.frameId)
      throw InputError(params_.cloudTopic,
                       "cloud in frame '" + cloud.header.frame_id + "', expected '" + params_.frameId + "'");
    setMap(sceneFromCloud(cloud, params_.cloudResolution, params_.cloudBounds, params_.cloudTopic));
  } catch (const InputError& e) {
    publishError("map_error", e.what());
  }
}

void PlannerNode::onGoal(const geometry_msgs::PoseStamped& goal) {
  planAndPublish(std::nullopt, goal);
}

bool PlannerNode::onPlanService(nav_msgs::GetPlan::Request& request, nav_msgs::GetPlan::Response& response) {
  // nav_msgs/GetPlan: a start with an empty frame means "from where the robot is".
  std::optional<Eigen::Vector3d> start;
  if (!request.start.header.frame_id.empty()) {
    const auto& p = request.start.pose.position;
    start = Eigen::Vector3d(p.x, p.y, p.z);
    if (request.start.header.frame_id != params_.frameId) {
      publishError("input_error", "~plan: start in frame '" + request.start.header.frame_id +
                                      "', expected '" + params_.frameId + "'");
      return true;
    }
  }
  response.plan = planAndPublish(start, request.goal);
  return true;
}

Eigen::Vector3d PlannerNode::resolveStart(const std::optional<Eigen::Vector3d>& start) const {
  if (start) return *start;
  if (odomPosition_) return *odomPosition_;
  if (scene_->start) return scene_->start->position;
  throw InputError("~odom", "no start: no odometry received and the map defines no start");
}

nav_msgs::Path PlannerNode::planAndPublish(const std::optional<Eigen::Vector3d>& start,
                                           const geometry_msgs::PoseStamped& goal) {
  try {
    if (!problem_) throw InputError("map", "no map loaded yet");
    if (!goal.header.frame_id.empty() && goal.header.frame_id != params_.frameId)
      throw InputError("goal", "in frame '" + goal.header.frame_id + "', expected '" + params_.frameId + "'");
    // As makePlanningProblem with --start and --goal given (the map was checked in setMap).
    PlanningProblem problem = *problem_;
    problem.startPosition = resolveStart(start);
    problem.goalPosition = Eigen::Vector3d(goal.pose.position.x, goal.pose.position.y,
                                           params_.goalZ ? *params_.goalZ : goal.pose.position.z);
    if (!problem.startPosition.allFinite() || !scene_->bounds.contains(problem.startPosition))
      throw InputError("start", "lies outside the scene bounds");
    if (!problem.goalPosition.allFinite() || !scene_->bounds.contains(problem.goalPosition))
      throw InputError("goal", "lies outside the scene bounds");
    const PlanRunResult run = runPlanPipeline(problem, pipeline_, registry_);
    const ros::Time stamp = ros::Time::now();
    const std::vector<FlatSample> samples = planSamples(run.record);
    const nav_msgs::Path path = toPath(samples, params_.frameId, stamp);
    if (run.success()) {
      path_.publish(path);
      trajectory_.publish(toTrajectory(samples, params_.frameId, params_.childFrameId, stamp));
      radius_.publish(toRadiusTrajectory(samples, params_.frameId, stamp));
      markers_.publish(planMarkers(samples, run.record.payload, params_.frameId, stamp, markerOptions_));
    } else {
      ROS_WARN_STREAM("morphplan: " << toString(run.record.status) << ": " << run.record.message);
    }
    std_msgs::String status;
    status.data = planSummaryJson(run.record, run.record.attempts, run.record.wallTimeS);
    status_.publish(status);
    return run.success() ? path : nav_msgs::Path();
  } catch (const InputError& e) {
    publishError("input_error", e.what());
  } catch (const NoSolutionError& e) {
    publishError("no_solution", e.what());
  } catch (const std::exception& e) {
    // Anything else is a bug, but one request must not take the node down with it.
    publishError("internal_error", e.what());
  }
  return nav_msgs::Path();
}

}  // namespace morphplan::rosio
