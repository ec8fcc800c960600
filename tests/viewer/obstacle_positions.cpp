// The oracle of the viewer's moving-obstacle test: the C++ motion model's centre of every
// moving obstacle of a scene at given times, straight from DynamicObstacle::centreAt.
//   viewer_obstacle_positions SCENE.yaml T1 [T2 ...]   ->   "name t x y z" per obstacle and time
#include <cstdio>
#include <exception>
#include <string>

#include "core/scene.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: viewer_obstacle_positions SCENE T1 [T2 ...]\n");
    return 2;
  }
  try {
    const morphplan::ScenePtr scene = morphplan::loadScene(argv[1]);
    for (int i = 2; i < argc; ++i) {
      const double t = std::stod(argv[i]);
      for (const auto& o : scene->dynamicObstacles) {
        const Eigen::Vector3d c = o.centreAt(t);
        std::printf("%s %.9f %.9f %.9f %.9f\n", o.name.c_str(), t, c.x(), c.y(), c.z());
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
