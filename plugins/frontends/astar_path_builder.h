#pragma once
// Result building of the kinodynamic A* (kinodynamic_astar.h): the chain of search nodes from the
// start to the node the final shot left from, turned into time-stamped waypoints (each node, and
// every output_dt along shots and passage segments), the path cost and its length.
#include <Eigen/Core>
#include <vector>

#include "core/frontend_result.h"
#include "plugins/frontends/astar_node_pool.h"
#include "plugins/frontends/astar_shots.h"

namespace morphplan {

/** Fills result.waypoints, result.stats.cost and result.stats.pathLength for the path through
 *  the nodes from the start to `last`, then `shot` from `last` to `goal` (at rest).
 *  @param passageEdges the edges nodes reached through a passage refer to (AStarNode::macro);
 *  @param outputDt waypoint spacing along shots and segments, s. Path length sums eight chords
 *  per primitive and per output interval of a shot. */
void buildAStarPath(const AStarNodePool& pool, const std::vector<PassageEdge>& passageEdges, int last,
                    const CubicShot& shot, const Eigen::Vector4d& goal, double outputDt,
                    FrontEndResult& result);

}  // namespace morphplan
