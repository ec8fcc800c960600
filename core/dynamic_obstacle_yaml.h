#pragma once
// The `dynamic_obstacles:` list of a scene YAML (schema in docs/SCENES.md): parsing with every
// key checked, and the fixed-order text saveScene writes so a round trip is byte-stable.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/dynamic_obstacle.h"

namespace morphplan {

/** Parses the list. InputError naming `context[i].<key>` on unknown keys, missing or
 *  non-positive sizes, a motion block with none or more than one law, non-increasing waypoint
 *  times, duplicate names, and everything DynamicObstacle::validate rejects. Unnamed obstacles
 *  are called `obstacle_<index>`. */
std::vector<DynamicObstacle> parseDynamicObstacles(const YAML::Node& list, const std::string& context);

/** The `dynamic_obstacles:` block (with its trailing newline), empty for an empty list. */
std::string dynamicObstaclesYaml(const std::vector<DynamicObstacle>& obstacles);

/** "sphere", "box" or "cylinder". */
std::string dynamicObstacleShapeName(DynamicObstacle::Shape shape);

/** "constant_velocity", "waypoints" or "bounce". */
std::string obstacleMotionName(ObstacleMotion::Kind kind);

}  // namespace morphplan
