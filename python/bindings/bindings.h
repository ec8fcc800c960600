#pragma once
// The pieces of the `morphplan` Python module (one file per concept; module.cpp assembles them).
// A thin layer: every answer comes from the C++ libraries, and errors keep their one-line
// messages (InputError -> morphplan.InputError, NoSolutionError -> morphplan.NoSolutionError).
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "collision/distance_field.h"
#include "collision/fcl_checker.h"
#include "core/payload.h"
#include "core/plan_record.h"
#include "core/robot_model.h"
#include "core/scene.h"

namespace morphplan::python {

/** A loaded or generated scene with the collision models built on first use, so repeated
 *  queries from Python do not rebuild them. */
class PyScene {
 public:
  /** Wraps a scene (never null). */
  explicit PyScene(ScenePtr scene);
  /** The scene. */
  const ScenePtr& scene() const { return scene_; }
  /** The whole scene's distance field (saturated at 2 m, as `morphplan check`). */
  DistanceFieldPtr field() const;
  /** The exact checker for this body shape (cached by its geometry). */
  std::shared_ptr<const FclCollisionChecker> checker(const BodyShape& shape) const;

 private:
  ScenePtr scene_;
  mutable std::mutex mutex_;
  mutable DistanceFieldPtr field_;
  mutable std::map<std::string, std::shared_ptr<const FclCollisionChecker>> checkers_;
};

/** The robot every function uses (the default model). */
RobotModelPtr defaultRobot();

/** The plan record of a morphplan.PlanResult, or nullptr when `o` is not one. */
const PlanRecord* planRecordOf(const pybind11::object& o);

/** Maps the library's exceptions onto Python ones. */
void bindErrors(pybind11::module_& m);
/** Scene, Payload, load_scene, generate_scene, scene_presets. */
void bindScene(pybind11::module_& m);
/** check, clearance, collision_bench. */
void bindCollision(pybind11::module_& m);
/** plan and PlanResult. */
void bindPlan(pybind11::module_& m);
/** track and TrackResult. */
void bindTrack(pybind11::module_& m);
/** plugins and describe (the registry's names). */
void bindRegistry(pybind11::module_& m);

}  // namespace morphplan::python
