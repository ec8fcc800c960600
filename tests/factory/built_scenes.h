#pragma once
// Small hand-built scenes: from primitives (rasterised as a scene YAML would be) or straight in
// an octree, and the wall-with-a-gap family the front-end and determinism tests share.
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/scene.h"

namespace morphplan::test {

/** Width (and height) of the square gap of wallScene(): between 2 (r_min + margin) and
 *  2 (r_max + margin), so it is open at r_min only. */
constexpr double kGapSize = 0.40;

/** A scene from primitives inside `bounds` at `resolution`, rasterised like a scene YAML's. */
ScenePtr sceneFromPrimitives(const std::string& name, const std::vector<Primitive>& primitives,
                             const Bounds& bounds, double resolution);

/** An axis-aligned box primitive. */
Primitive box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size);

/** Marks every voxel of `tree` whose centre lies in [lo, hi] occupied. */
void addBox(octomap::OcTree& tree, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/** A scene named "test" around an octree built by hand, with bounds [lo, hi]. */
Scene octreeScene(std::shared_ptr<octomap::OcTree> tree, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi);

/** Bounds [0,6] x [-3,3] x [0,2] of the wall family. */
Bounds wallBounds();

/** wallBounds() with one small box in a corner only (an empty map is not a scene), 0.05 m. */
ScenePtr openScene();

/** A wall at x = 3 over y in [-2, 2], full height, with one square gap of kGapSize at (3, 0, 1);
 *  the wall can be bypassed around its ends (|y| > 2). 0.05 m. */
ScenePtr wallScene();

/** The point (5, 0, 1) sealed in a hollow box (no path reaches it). 0.05 m. */
ScenePtr sealedGoalScene();

/** The enclosed-room scene of the reachability tests: sealedGoalScene() with its start and goal
 *  set, (1, 0, 1) outside and (5, 0, 1) inside the room; goalInside = false swaps them (the
 *  start is enclosed). */
ScenePtr enclosedRoomScene(bool goalInside);

/** Diameter of shaftScene()'s hole: 2 r_max - 0.06 m (the check's voxel slack at 0.025 m is below
 *  0.02 m), 2 r_min + 0.1 m. */
constexpr double kShaftHoleDiameter = 0.36;

/** A vertical shaft: bounds [0, 1.2] x [0, 1.2] x [0, 1.5], a 0.1 m floor slab at z = 1.05 over
 *  the whole cross-section with one round hole of kShaftHoleDiameter centred at (0.6, 0.6); start
 *  (0.6, 0.6, 0.5) below, goal (0.6, 0.6, 1.3) above (the smaller side). Any attitude of the body
 *  has a horizontal diameter 2 r, so only a body shrunk below the hole gets through. 0.025 m. */
ScenePtr shaftScene();

}  // namespace morphplan::test
