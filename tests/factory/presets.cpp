#include "tests/factory/presets.h"

#include <map>
#include <memory>
#include <mutex>

namespace morphplan::test {

SceneGeneratorOptions smallPresetOptions(const std::string& preset) {
  SceneGeneratorOptions o;
  if (preset == "narrow_gaps") {
    // Two walls keep both ways through a wall (its 0.40 m gap at a small radius, its open end at
    // any radius) while the corridor stays short.
    o.length = 16.0;
    o.width = 5.0;
    o.wallCount = 2;
  } else if (preset == "pillars") {
    o.length = 8.0;
    o.width = 4.0;
    o.pillarCount = 8;
  }
  return o;
}

ScenePtr presetScene(const std::string& preset) {
  static std::mutex mutex;
  static std::map<std::string, ScenePtr> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(preset);
  if (it == cache.end())
    it = cache
             .emplace(preset,
                      std::make_shared<Scene>(generateScene(preset, kPresetSeed, smallPresetOptions(preset))))
             .first;
  return it->second;
}

RobotModelPtr testRobot() {
  static const RobotModelPtr robot = RobotModel::loadDefault();
  return robot;
}

}  // namespace morphplan::test
