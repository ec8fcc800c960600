// An outside program using the installed library: loads the installed robot and lists the
// registered plugins.
#include <iostream>

#include "core/robot_model.h"
#include "pipeline/builtin_plugins.h"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const std::string configs = argv[1];
  auto robot = morphplan::RobotModel::load(configs + "/robots/rr.urdf", configs + "/robots/rr.yaml");
  std::cout << "mass at r_max: " << robot->massProperties(robot->maxRadius()).mass << " kg\n";
  const morphplan::PluginRegistry registry = morphplan::makeBuiltinRegistry();
  std::cout << "front-ends:";
  for (const auto& n : registry.frontEndNames()) std::cout << ' ' << n;
  std::cout << "\noptimizers:";
  for (const auto& n : registry.optimizerNames()) std::cout << ' ' << n;
  std::cout << "\ncontrollers:";
  for (const auto& n : registry.controllerNames()) std::cout << ' ' << n;
  std::cout << '\n';
  return 0;
}
