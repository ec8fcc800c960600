#pragma once
// The ignore-motion baseline of issue 17 (PlanRunOptions::ignoreDynamicObstacles): the scene's
// moving obstacles frozen where they are at one instant and rasterised into the static map, so a
// planner that knows no time plans around them as if they stood still. The plan is then
// verified against the real motion, which is what shows the check has teeth.
#include "core/scene.h"

namespace morphplan {

/** A copy of `scene` whose octree also holds every moving obstacle at scene time `timeS` (a box
 *  as a box, a cylinder as a cylinder, a sphere as the upright cylinder around it) and whose
 *  dynamicObstacles is empty. The scene itself when it has no moving obstacles. */
ScenePtr freezeDynamicObstacles(const ScenePtr& scene, double timeS);

}  // namespace morphplan
