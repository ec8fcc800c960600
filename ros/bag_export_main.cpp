// morphplan_ros_export: the ROS half of `morphplan export --rosbag OUT.bag PLAN.json [TRACK.csv]`.
// The morphplan command runs it (app/ may not link ros/, docs/ROS.md "Bags"); it can be run alone.
#include <iostream>

#include "core/errors.h"
#include "ros/bag_export.h"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::cerr << "error: usage: morphplan_ros_export OUT.bag PLAN.json [TRACK.csv]\n";
    return 2;
  }
  try {
    const auto summary = morphplan::rosio::exportRosbag(argv[1], argv[2], argc == 4 ? argv[3] : "");
    std::cout << "bag " << argv[1] << "\n";
    std::cout << "plan_messages " << summary.planMessages << "\n";
    std::cout << "track_rows " << summary.trackRows << "\n";
  } catch (const morphplan::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  }
  return 0;
}
