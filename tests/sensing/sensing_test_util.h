#pragma once
// Analytic scenes and sensor settings of the sensing tests.
#include <octomap/OcTree.h>

#include <memory>

#include "sim/range_sensor_config.h"
#include "tests/factory/built_scenes.h"

namespace morphplan::test {

/** x of the wall's near face in wallTree(), m. */
constexpr double kWallFaceX = 3.0;

/** A 0.1 m octree holding only a wall: x in [3.0, 3.2], y in [-20, 20], z in [-10, 12] (its near
 *  face is the plane x = 3 exactly, since voxel faces lie on multiples of 0.1 m). */
inline std::shared_ptr<const octomap::OcTree> buildWallTree(double faceX) {
  auto tree = std::make_shared<octomap::OcTree>(0.1);
  addBox(*tree, {faceX, -20.0, -10.0}, {faceX + 0.2, 20.0, 12.0});
  return tree;
}

/** The wall tree (the one at x = 3 built once per process). */
inline std::shared_ptr<const octomap::OcTree> wallTree(double faceX = kWallFaceX) {
  if (faceX != kWallFaceX) return buildWallTree(faceX);
  static const std::shared_ptr<const octomap::OcTree> shared = buildWallTree(kWallFaceX);
  return shared;
}

/** A noiseless depth camera: 87 x 58 deg, 15 x 11 rays (a centre ray), 0.3-6 m. */
inline RangeSensorConfig cameraConfig() {
  RangeSensorConfig c;
  c.name = "camera";
  c.kind = RangeSensorConfig::Kind::DepthCamera;
  c.rateHz = 15.0;
  c.minRangeM = 0.3;
  c.maxRangeM = 6.0;
  c.horizontalFovDeg = 87.0;
  c.verticalFovDeg = 58.0;
  c.columns = 15;
  c.rows = 11;
  return c;
}

/** A noiseless 16-beam lidar: +-15 deg, 90 columns, 0.5-10 m. */
inline RangeSensorConfig lidarConfig() {
  RangeSensorConfig c;
  c.name = "lidar";
  c.kind = RangeSensorConfig::Kind::Lidar;
  c.rateHz = 10.0;
  c.minRangeM = 0.5;
  c.maxRangeM = 10.0;
  c.horizontalFovDeg = 360.0;
  c.verticalFovDeg = 30.0;
  c.columns = 90;
  c.rows = 16;
  return c;
}

}  // namespace morphplan::test
