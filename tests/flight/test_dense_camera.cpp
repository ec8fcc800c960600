// The shipped depth camera carves the known map without gaps between its rays: one scan of a
// wall 3.5 m ahead makes every voxel in front of it within the field of view known free (a
// sparser grid leaves unknown voxels between the rays, which the planning view counts as
// occupied), and no voxel behind the wall becomes known.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>

#include "collision/known_map.h"
#include "sim/range_sensor.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/files.h"

namespace morphplan::test {
namespace {

struct Counts {
  std::size_t inView = 0, notFree = 0, behind = 0, behindKnown = 0, faceOccupied = 0;
};

// One noiseless scan from (0.5, 0, 1) along +x at a wall whose near face is x = 4.
Counts scanWall(RangeSensorConfig config) {
  config.rangeNoiseStdM = 0.0;
  config.dropoutProbability = 0.0;
  auto truth = std::make_shared<octomap::OcTree>(0.1);
  addBox(*truth, {4.0, -6.0, -4.0}, {4.2, 6.0, 6.0});
  const RangeSensor sensor(config, truth, 1);
  const RangeScan scan = sensor.scan({0.5, 0.0, 1.0}, Eigen::Quaterniond::Identity(), 0.0);
  Bounds b;
  b.min = {0.0, -4.0, -1.0};
  b.max = {5.0, 4.0, 3.0};
  KnownMap map(b, 0.1, 1.0, BodyShape{});
  map.insertScan(scan.origin, scan.hits, scan.freeEnds, scan.maxRangeM);
  // Inside the field of view with a 2 deg margin, 0.6 to 3.4 m from the sensor, in front of the wall.
  const double kDeg = M_PI / 180.0;
  const double tx = std::tan((0.5 * config.horizontalFovDeg - 2.0) * kDeg);
  const double ty = std::tan((0.5 * config.verticalFovDeg - 2.0) * kDeg);
  Counts c;
  for (double x = 0.05; x < 5.0; x += 0.1)
    for (double y = -3.95; y < 4.0; y += 0.1)
      for (double z = -0.95; z < 3.0; z += 0.1) {
        const Eigen::Vector3d p(x, y, z), d = p - scan.origin;
        if (x > 4.25) {
          ++c.behind;
          c.behindKnown += map.knowledge(p) != VoxelKnowledge::Unknown;
          continue;
        }
        const bool inView = d.x() > 0.0 && std::abs(d.y()) < tx * d.x() && std::abs(d.z()) < ty * d.x();
        if (!inView) continue;
        if (x > 3.9 && x < 4.1) {  // the return lands on the face: either voxel
          c.faceOccupied += map.knowledge(p) == VoxelKnowledge::Occupied;
          continue;
        }
        if (d.norm() < 0.6 || d.norm() > 3.4) continue;
        ++c.inView;
        c.notFree += map.knowledge(p) != VoxelKnowledge::Free;
      }
  return c;
}

TEST(DenseCamera, ShippedCameraCarvesEveryVoxelInViewAndNothingBehindAReturn) {
  const Counts shipped = scanWall(loadRangeSensorConfig(sourcePath("configs/sensors/depth_camera.yaml")));
  EXPECT_GT(shipped.inView, 5000u);
  EXPECT_EQ(shipped.notFree, 0u);
  EXPECT_GT(shipped.behind, 1000u);
  EXPECT_EQ(shipped.behindKnown, 0u);
  EXPECT_GT(shipped.faceOccupied, 100u);
  // The oracle can fail: the former 20 x 14 grid leaves voxels between its rays unknown.
  RangeSensorConfig sparse = loadRangeSensorConfig(sourcePath("configs/sensors/depth_camera.yaml"));
  sparse.columns = 20;
  sparse.rows = 14;
  const Counts few = scanWall(sparse);
  EXPECT_GT(few.notFree, few.inView / 4);
  EXPECT_EQ(few.behindKnown, 0u);
}

}  // namespace
}  // namespace morphplan::test
