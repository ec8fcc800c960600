#pragma once
// morphplan_planner_node: the plan pipeline behind ROS topics. A goal (topic or ~plan service)
// is planned from the latest odometry (or the map's start) on the loaded or streamed map, and
// the result is published as a path, a 100 Hz trajectory, the radius trajectory, markers and a
// status JSON. A bad goal or map is reported on ~status; the node keeps serving.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include <optional>
#include <string>

#include "core/robot_model.h"
#include "core/scene.h"
#include "pipeline/pipeline_config.h"
#include "plugins/api/planning_problem.h"
#include "plugins/api/registry.h"
#include "ros/plan_markers.h"

namespace morphplan::rosio {

/** The node's parameters (docs/ROS.md lists them with their defaults). */
struct PlannerNodeParams {
  std::string pipeline, map, cloudTopic, robotConfig, frameId = "world", childFrameId = "base_link";
  /** Voxel size of a map built from ~cloud_topic, m. */
  double cloudResolution = 0.08;
  /** Planning bounds of a cloud map (empty: the cloud's bounding box). */
  std::optional<Bounds> cloudBounds;
  std::optional<std::uint64_t> seed;
  /** Height given to every goal, m (RViz's 2D Nav Goal tool publishes z = 0). */
  std::optional<double> goalZ;
};

/** Reads the private parameters; InputError naming the parameter when one is missing or malformed. */
PlannerNodeParams readPlannerParams(const ros::NodeHandle& pnh);

/** The planner node's state and callbacks. */
class PlannerNode {
 public:
  /** Loads the pipeline and robot (InputError: the node cannot start) and the map (a bad map is
   *  reported on ~status and the node waits for the next one), then advertises and subscribes. */
  PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, PlannerNodeParams params);

 private:
  void onGoal(const geometry_msgs::PoseStamped& goal);
  void onOdom(const nav_msgs::Odometry& odom);
  void onCloud(const sensor_msgs::PointCloud2& cloud);
  bool onPlanService(nav_msgs::GetPlan::Request& request, nav_msgs::GetPlan::Response& response);
  /** Plans from `start` (or the odometry / the map's start) to `goal` and publishes the outputs;
   *  returns the path (empty when there is no plan). Never throws. */
  nav_msgs::Path planAndPublish(const std::optional<Eigen::Vector3d>& start,
                                const geometry_msgs::PoseStamped& goal);
  void setMap(ScenePtr scene);
  void publishError(const std::string& status, const std::string& message);
  Eigen::Vector3d resolveStart(const std::optional<Eigen::Vector3d>& start) const;

  PlannerNodeParams params_;
  PipelineConfig pipeline_;
  RobotModelPtr robot_;
  PluginRegistry registry_;
  MarkerOptions markerOptions_;
  ScenePtr scene_;
  /** The query on the current map with its collision models (distance field, FCL octree),
   *  built once per map; each request sets its start and goal in a copy. */
  std::optional<PlanningProblem> problem_;
  std::optional<Eigen::Vector3d> odomPosition_;
  ros::Publisher path_, trajectory_, radius_, markers_, status_, mapCloud_;
  ros::Subscriber goalSub_, odomSub_, cloudSub_;
  ros::ServiceServer planService_;
};

}  // namespace morphplan::rosio
