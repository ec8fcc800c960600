#include "ros/cloud_map.h"

#include <octomap/OcTree.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>

#include "core/errors.h"

namespace morphplan::rosio {
namespace {

bool hasFloatField(const sensor_msgs::PointCloud2& cloud, const std::string& name) {
  for (const auto& f : cloud.fields)
    if (f.name == name && f.datatype == sensor_msgs::PointField::FLOAT32 && f.count == 1) return true;
  return false;
}

}  // namespace

ScenePtr sceneFromCloud(const sensor_msgs::PointCloud2& cloud, double resolution,
                        const std::optional<Bounds>& bounds, const std::string& where) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) throw InputError(where, "resolution must be > 0");
  for (const char* f : {"x", "y", "z"})
    if (!hasFloatField(cloud, f))
      throw InputError(where, std::string("cloud has no float32 field '") + f + "'");
  if (cloud.data.size() < static_cast<std::size_t>(cloud.row_step) * cloud.height ||
      static_cast<std::size_t>(cloud.point_step) * cloud.width > cloud.row_step)
    throw InputError(where, "cloud data is shorter than its width, height and steps say");
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  std::size_t inserted = 0;
  for (sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z"); x != x.end();
       ++x, ++y, ++z) {
    if (!std::isfinite(*x) || !std::isfinite(*y) || !std::isfinite(*z)) continue;
    tree->updateNode(octomap::point3d(*x, *y, *z), true);
    ++inserted;
  }
  if (inserted == 0) throw InputError(where, "cloud has no finite point");
  auto scene = std::make_shared<Scene>();
  scene->name = "cloud";
  scene->sourcePath = where;
  scene->resolution = resolution;
  scene->octree = tree;
  if (bounds) {
    scene->bounds = *bounds;
  } else {
    double x0, y0, z0, x1, y1, z1;
    tree->getMetricMin(x0, y0, z0);
    tree->getMetricMax(x1, y1, z1);
    scene->bounds.min = Eigen::Vector3d(x0, y0, z0);
    scene->bounds.max = Eigen::Vector3d(x1, y1, z1);
  }
  return scene;
}

sensor_msgs::PointCloud2 sceneToCloud(const Scene& scene, const std::string& frameId,
                                      const ros::Time& stamp) {
  const octomap::OcTree& tree = *scene.octree;
  const double res = tree.getResolution();
  std::vector<Eigen::Vector3f> points;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    // A pruned leaf covers (size / res)^3 finest voxels; each becomes one point at its centre.
    const int n = static_cast<int>(std::lround(it.getSize() / res));
    const octomap::point3d c = it.getCoordinate();
    const double half = it.getSize() / 2.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          points.emplace_back(static_cast<float>(c.x() - half + (i + 0.5) * res),
                              static_cast<float>(c.y() - half + (j + 0.5) * res),
                              static_cast<float>(c.z() - half + (k + 0.5) * res));
  }
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = frameId;
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z");
  for (const Eigen::Vector3f& p : points) {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x;
    ++y;
    ++z;
  }
  return cloud;
}

}  // namespace morphplan::rosio
