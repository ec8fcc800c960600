// Entry point of morphplan_planner_node (docs/ROS.md).
#include <iostream>

#include "core/errors.h"
#include "ros/planner_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "morphplan_planner");
  ros::NodeHandle nh, pnh("~");
  try {
    morphplan::rosio::PlannerNode node(nh, pnh, morphplan::rosio::readPlannerParams(pnh));
    ros::spin();
  } catch (const morphplan::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
