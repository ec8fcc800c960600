#include "tests/factory/built_scenes.h"

#include <cmath>

namespace morphplan::test {

ScenePtr sceneFromPrimitives(const std::string& name, const std::vector<Primitive>& primitives,
                             const Bounds& bounds, double resolution) {
  auto scene = std::make_shared<Scene>();
  scene->name = name;
  scene->bounds = bounds;
  scene->resolution = resolution;
  scene->primitives = primitives;
  scene->octree = rasterisePrimitives(primitives, bounds, resolution);
  return scene;
}

Primitive box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  Primitive p;
  p.kind = Primitive::Kind::Box;
  p.centre = centre;
  p.size = size;
  return p;
}

void addBox(octomap::OcTree& tree, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const double res = tree.getResolution();
  for (double x = (std::floor(lo.x() / res) + 0.5) * res; x <= hi.x(); x += res)
    for (double y = (std::floor(lo.y() / res) + 0.5) * res; y <= hi.y(); y += res)
      for (double z = (std::floor(lo.z() / res) + 0.5) * res; z <= hi.z(); z += res)
        if (x >= lo.x() && y >= lo.y() && z >= lo.z()) tree.updateNode(octomap::point3d(x, y, z), true);
}

Scene octreeScene(std::shared_ptr<octomap::OcTree> tree, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi) {
  Scene scene;
  scene.name = "test";
  scene.bounds.min = lo;
  scene.bounds.max = hi;
  scene.resolution = tree->getResolution();
  scene.octree = std::move(tree);
  return scene;
}

Bounds wallBounds() {
  Bounds b;
  b.min = Eigen::Vector3d(0, -3, 0);
  b.max = Eigen::Vector3d(6, 3, 2);
  return b;
}

ScenePtr openScene() {
  return sceneFromPrimitives("open", {box({5.7, 2.7, 0.2}, {0.2, 0.2, 0.2})}, wallBounds(), 0.05);
}

ScenePtr wallScene() {
  Primitive wall;
  wall.kind = Primitive::Kind::Wall;
  wall.centre = Eigen::Vector3d(3.0, 0.0, 1.0);
  wall.size = Eigen::Vector3d(0.2, 4.0, 2.0);
  Primitive::Gap gap;
  gap.centre = Eigen::Vector3d(3.0, 0.0, 1.0);
  gap.width = kGapSize;
  gap.height = kGapSize;
  wall.gaps.push_back(gap);
  return sceneFromPrimitives("wall_gap", {wall}, wallBounds(), 0.05);
}

ScenePtr sealedGoalScene() {
  const Eigen::Vector3d c(5.0, 0.0, 1.0);
  const double s = 1.2, t = 0.1;
  const std::vector<Primitive> prims = {
      box(c + Eigen::Vector3d(0.5 * s, 0, 0), {t, s + t, s + t}),
      box(c - Eigen::Vector3d(0.5 * s, 0, 0), {t, s + t, s + t}),
      box(c + Eigen::Vector3d(0, 0.5 * s, 0), {s + t, t, s + t}),
      box(c - Eigen::Vector3d(0, 0.5 * s, 0), {s + t, t, s + t}),
      box(c + Eigen::Vector3d(0, 0, 0.5 * s), {s + t, s + t, t}),
      box(c - Eigen::Vector3d(0, 0, 0.5 * s), {s + t, s + t, t}),
  };
  return sceneFromPrimitives("sealed_goal", prims, wallBounds(), 0.05);
}

}  // namespace morphplan::test

namespace morphplan::test {

ScenePtr enclosedRoomScene(bool goalInside) {
  auto scene = std::make_shared<Scene>(*sealedGoalScene());
  const Eigen::Vector3d outside(1.0, 0.0, 1.0), inside(5.0, 0.0, 1.0);
  scene->name = goalInside ? "enclosed_goal" : "enclosed_start";
  scene->start = EndpointState{goalInside ? outside : inside, std::nullopt};
  scene->goal = EndpointState{goalInside ? inside : outside, std::nullopt};
  return scene;
}

ScenePtr shaftScene() {
  const double res = 0.025, hole = 0.5 * kShaftHoleDiameter;
  auto tree = std::make_shared<octomap::OcTree>(res);
  for (double x = 0.5 * res; x < 1.2; x += res)
    for (double y = 0.5 * res; y < 1.2; y += res)
      for (double z = 1.0 + 0.5 * res; z < 1.1; z += res)
        if (std::hypot(x - 0.6, y - 0.6) >= hole) tree->updateNode(octomap::point3d(x, y, z), true);
  auto scene = std::make_shared<Scene>(octreeScene(tree, {0.0, 0.0, 0.0}, {1.2, 1.2, 1.5}));
  scene->name = "shaft";
  scene->start = EndpointState{{0.6, 0.6, 0.5}, std::nullopt};
  scene->goal = EndpointState{{0.6, 0.6, 1.3}, std::nullopt};
  return scene;
}

}  // namespace morphplan::test
