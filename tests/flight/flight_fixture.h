#pragma once
// Small scenes and settings shared by the flight-loop tests: a 7 x 4 x 2 m room at 0.1 m with
// start (0.7, 0, 1) and goal (6, 0, 1), with or without a wall across the direct line.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

#include "core/scene.h"
#include "pipeline/flight_loop.h"
#include "pipeline/pipeline_config.h"

namespace morphplan::test {

/** The room; `wall` adds a 0.2 m wall at x = 3.5 over y in [-1.2, 1.2], full height, which
 *  blocks the direct line and is bypassed round its ends. */
ScenePtr flightRoom(bool wall);

/** shape_adaptive.yaml as shipped. */
PipelineConfig flightPipeline();

/** Flight settings for the tests: geometric controller, depth camera, horizon 6 m, 20 s. */
FlightOptions flightOptions(const std::string& sensorPath);

/** A copy of the shipped depth camera edited by `edit`, in a scratch directory; returns its path. */
std::string sensorFile(const std::string& name, const std::function<void(YAML::Node&)>& edit);

}  // namespace morphplan::test
