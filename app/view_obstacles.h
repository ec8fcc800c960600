#pragma once
// The moving obstacles of a scene as viewer page data (docs/VIEWER.md): each shape with its
// centre sampled from the C++ motion model (core/dynamic_obstacle.h) at every instant where the
// motion bends (waypoint times, bounces off a face) plus a fixed step, so the page's linear
// interpolation between samples reproduces the model instead of re-implementing it in JS.
#include <nlohmann/json.hpp>

#include "core/scene.h"

namespace morphplan::app {

/** `scene.moving_obstacles`: [{name, shape, size | radius, height, t: [...], c: [x, y, z, ...]}]
 *  over scene times [0, horizonS] (sample times ascending, centres in metres, 0.1 mm). */
nlohmann::json movingObstaclesJson(const Scene& scene, double horizonS);

/** The page's time span: the longest plan or log in `data`; with no plans nor logs and moving
 *  obstacles in the scene, the last waypoint time or 10 s, whichever is larger. */
double pageDurationS(const nlohmann::json& data, const Scene& scene);

}  // namespace morphplan::app
