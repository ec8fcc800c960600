#include "ros/robot_description.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"

namespace morphplan::rosio {

RobotModelPtr loadRobotFromParams(const ros::NodeHandle& nh, const std::string& robotConfig) {
  std::string urdf;
  if (!nh.getParam("/robot_description", urdf)) {
    if (!robotConfig.empty()) throw InputError("~robot_config", "given without /robot_description");
    return RobotModel::loadDefault();
  }
  if (robotConfig.empty())
    throw InputError("~robot_config", "needed with /robot_description (actuator YAML)");
  // RobotModel reads a URDF file; the parameter holds its text, so it goes through a private
  // temporary file, removed again at once.
  std::string path = (std::filesystem::temp_directory_path() / "morphplan_robot_XXXXXX.urdf").string();
  const int fd = mkstemps(path.data(), 5);
  if (fd < 0) throw InputError("/robot_description", "cannot create a temporary file for the URDF");
  close(fd);
  std::ofstream(path) << urdf;
  try {
    RobotModelPtr robot = RobotModel::load(path, robotConfig);
    std::filesystem::remove(path);
    return robot;
  } catch (const InputError& e) {
    std::filesystem::remove(path);
    throw InputError("/robot_description", e.what());
  }
}

}  // namespace morphplan::rosio
