#include "flight_fixture.h"

#include <fstream>

#include "tests/factory/built_scenes.h"
#include "tests/factory/files.h"
#include "tests/factory/problems.h"

namespace morphplan::test {

ScenePtr flightRoom(bool wall) {
  Bounds bounds;
  bounds.min = Eigen::Vector3d(0.0, -2.0, 0.0);
  bounds.max = Eigen::Vector3d(7.0, 2.0, 2.0);
  // A post in a corner: an empty map is not a scene.
  std::vector<Primitive> primitives{box({6.8, 1.8, 0.2}, {0.2, 0.2, 0.4})};
  if (wall) primitives.push_back(box({3.5, 0.0, 1.0}, {0.2, 2.4, 2.0}));
  auto scene = std::const_pointer_cast<Scene>(
      sceneFromPrimitives(wall ? "room_wall" : "room", primitives, bounds, 0.1));
  scene->start = EndpointState{Eigen::Vector3d(0.7, 0.0, 1.0), std::nullopt};
  scene->goal = EndpointState{Eigen::Vector3d(6.0, 0.0, 1.0), std::nullopt};
  return scene;
}

PipelineConfig flightPipeline() {
  return shippedPipeline("shape_adaptive.yaml");
}

FlightOptions flightOptions(const std::string& sensorPath) {
  FlightOptions o;
  o.sensorPath = sensorPath;
  o.controllerType = "geometric";
  o.horizonM = 6.0;
  o.maxFlightTimeS = 20.0;
  o.seed = 7;
  return o;
}

std::string sensorFile(const std::string& name, const std::function<void(YAML::Node&)>& edit) {
  const std::string dir = scratchDir("flight_" + name);
  const std::string path = dir + "/" + name + ".yaml";
  YAML::Node node = YAML::LoadFile(sourcePath("configs/sensors/depth_camera.yaml"));
  edit(node);
  YAML::Emitter out;
  out << node;
  std::ofstream(path) << out.c_str() << "\n";
  return path;
}

}  // namespace morphplan::test
