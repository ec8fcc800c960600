#include "pipeline/frozen_obstacles.h"

#include <octomap/OcTree.h>

namespace morphplan {
namespace {

Primitive frozenPrimitive(const DynamicObstacle& o, double timeS) {
  Primitive p;
  p.centre = o.centreAt(timeS);
  switch (o.shape) {
    case DynamicObstacle::Shape::Box:
      p.kind = Primitive::Kind::Box;
      p.size = o.size;
      break;
    case DynamicObstacle::Shape::Cylinder:
      p.kind = Primitive::Kind::Cylinder;
      p.radius = o.radius;
      p.height = o.height;
      break;
    case DynamicObstacle::Shape::Sphere:
      p.kind = Primitive::Kind::Cylinder;
      p.radius = o.radius;
      p.height = 2.0 * o.radius;
      break;
  }
  return p;
}

}  // namespace

ScenePtr freezeDynamicObstacles(const ScenePtr& scene, double timeS) {
  if (!scene || scene->dynamicObstacles.empty()) return scene;
  auto frozen = std::make_shared<Scene>(*scene);
  frozen->dynamicObstacles.clear();
  std::vector<Primitive> shapes;
  for (const DynamicObstacle& o : scene->dynamicObstacles) shapes.push_back(frozenPrimitive(o, timeS));
  const std::shared_ptr<octomap::OcTree> extra =
      rasterisePrimitives(shapes, scene->bounds, scene->resolution);
  auto tree = std::make_shared<octomap::OcTree>(*scene->octree);
  // Pruned leaves stand for a cube of voxels: every voxel of it is marked.
  const double res = scene->resolution;
  for (auto it = extra->begin_leafs(), end = extra->end_leafs(); it != end; ++it) {
    if (!extra->isNodeOccupied(*it)) continue;
    const int n = 1 << (extra->getTreeDepth() - it.getDepth());
    const octomap::point3d c = it.getCoordinate();
    const double first = -0.5 * (n - 1) * res;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int k = 0; k < n; ++k)
          tree->updateNode(octomap::point3d(static_cast<float>(c.x() + first + a * res),
                                            static_cast<float>(c.y() + first + b * res),
                                            static_cast<float>(c.z() + first + k * res)),
                           true);
  }
  tree->updateInnerOccupancy();
  frozen->octree = tree;
  // The map is no longer the file's: the distance field cache must not mistake it for it.
  frozen->mapPath.clear();
  frozen->mapDigest = 0;
  frozen->primitives.insert(frozen->primitives.end(), shapes.begin(), shapes.end());
  frozen->name = scene->name + "_frozen";
  return frozen;
}

}  // namespace morphplan
