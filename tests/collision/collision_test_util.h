#pragma once
// The room scene of the collision tests, built straight in an octree (the box helpers and the
// geb079 path come from tests/factory/).
#include <octomap/OcTree.h>

#include <memory>

#include "core/scene.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/files.h"

namespace morphplan::test {

/** A 4 x 4 x 2 m room at 0.1 m: a wall at x in [2.0, 2.2] (full height), a floor slab
 *  z in [0, 0.2] and a pillar 0.4 x 0.4 at (1, 3). Bounds [0,4] x [0,4] x [0,2]. */
inline Scene roomScene() {
  auto tree = std::make_shared<octomap::OcTree>(0.1);
  addBox(*tree, {2.0, 0.0, 0.0}, {2.2, 4.0, 2.0});
  addBox(*tree, {0.0, 0.0, 0.0}, {4.0, 4.0, 0.2});
  addBox(*tree, {0.8, 2.8, 0.0}, {1.2, 3.2, 2.0});
  return octreeScene(tree, {0.0, 0.0, 0.0}, {4.0, 4.0, 2.0});
}

}  // namespace morphplan::test
