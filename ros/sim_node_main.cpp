// Entry point of morphplan_sim_node (docs/ROS.md).
#include <iostream>

#include "core/errors.h"
#include "ros/sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "morphplan_sim");
  ros::NodeHandle nh, pnh("~");
  try {
    morphplan::rosio::SimNode node(nh, pnh, morphplan::rosio::readSimParams(pnh));
    ros::spin();
  } catch (const morphplan::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
