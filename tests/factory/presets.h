#pragma once
// Every scene preset of core/scene_generator.h at a small size, and the test robot, each built
// once per test process (the first call generates, later calls share it; thread-safe).
#include <cstdint>
#include <string>

#include "core/robot_model.h"
#include "core/scene.h"
#include "core/scene_generator.h"

namespace morphplan::test {

/** Seed of every factory preset. */
constexpr std::uint64_t kPresetSeed = 3;

/** The generator options of the small version of `preset`: narrow_gaps 16 x 5 m with two walls,
 *  pillars 8 x 4 m with eight pillars, grasp_transport at its fixed size (the generator has no
 *  smaller one). InputError for an unknown preset. */
SceneGeneratorOptions smallPresetOptions(const std::string& preset);

/** The small `preset` scene, seed kPresetSeed, generated once per process. */
ScenePtr presetScene(const std::string& preset);

/** The shipped robot (configs/robots), loaded once per process. */
RobotModelPtr testRobot();

}  // namespace morphplan::test
