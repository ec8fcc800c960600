// The ROS message conversions without a roscore: plan samples -> trajectory messages -> the
// simulator's reference, the narrow-passage finder, and map clouds both ways.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "core/errors.h"
#include "core/scene.h"
#include "ros/cloud_map.h"
#include "ros/plan_markers.h"
#include "ros/plan_messages.h"
#include "ros/reference_messages.h"

namespace morphplan::rosio {
namespace {

PiecewiseTrajectory oneQuintic() {
  TrajectoryPiece piece;
  piece.duration = 2.0;
  piece.coefficients << 1.0, -2.0, 1.2, 0.2,  //
      0.5, 0.3, 0.0, 0.0,                     //
      0.2, -0.1, 0.05, -0.01,                 //
      -0.03, 0.02, 0.0, 0.004,                //
      0.004, -0.003, 0.001, 0.0,              //
      -0.0002, 0.0001, 0.0, -0.0001;
  return PiecewiseTrajectory({piece});
}

TEST(RosMessages, ReferenceFromMessagesReproducesTheSampledQuintic) {
  const PiecewiseTrajectory original = oneQuintic();
  const std::vector<FlatSample> samples = sampleTrajectory(original, kSamplePeriodS);
  const ros::Time stamp(10.0);
  const auto traj = toTrajectory(samples, "world", "base_link", stamp);
  const auto radius = toRadiusTrajectory(samples, "world", stamp);
  ASSERT_EQ(traj.points.size(), samples.size());
  const PiecewiseTrajectory rebuilt = referenceFromMessages(traj, radius, "test");
  EXPECT_NEAR(rebuilt.duration(), original.duration(), 1e-9);
  for (double t = 0.0; t <= original.duration(); t += 0.0037)
    for (int order = 0; order < 3; ++order)
      EXPECT_LT((rebuilt.evaluate(t, order) - original.evaluate(t, order)).norm(), 1e-7) << t << " " << order;
}

TEST(RosMessages, ReferenceFromMessagesRejectsMismatchedHalves) {
  const std::vector<FlatSample> samples = sampleTrajectory(oneQuintic(), kSamplePeriodS);
  auto traj = toTrajectory(samples, "world", "base_link", ros::Time(1.0));
  auto radius = toRadiusTrajectory(samples, "world", ros::Time(1.0));
  radius.points.pop_back();
  EXPECT_THROW(referenceFromMessages(traj, radius, "test"), InputError);
  radius = toRadiusTrajectory(samples, "world", ros::Time(1.0));
  traj.points[3].velocities.clear();
  EXPECT_THROW(referenceFromMessages(traj, radius, "test"), InputError);
}

TEST(RosMessages, NarrowestSamplesAreTheRadiusMinimaBelowTheMargin) {
  std::vector<FlatSample> s(9);
  const double r[] = {0.211, 0.18, 0.15, 0.15, 0.19, 0.205, 0.14, 0.2, 0.211};
  for (int i = 0; i < 9; ++i) s[i].r = r[i];
  EXPECT_EQ(narrowestSamples(s, 0.211, 0.01), (std::vector<std::size_t>{2, 6}));
  EXPECT_TRUE(narrowestSamples(s, 0.211, 0.1).empty());
}

TEST(RosMessages, MapCloudRoundTripKeepsEveryOccupiedVoxel) {
  Primitive box;
  box.centre = Eigen::Vector3d(1.0, 0.5, 0.6);
  box.size = Eigen::Vector3d(0.8, 0.4, 1.2);
  Scene scene;
  scene.bounds = Bounds{Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(3, 2, 2)};
  scene.resolution = 0.1;
  scene.octree = rasterisePrimitives({box}, scene.bounds, 0.1);
  const auto cloud = sceneToCloud(scene, "world", ros::Time(1.0));
  const ScenePtr back = sceneFromCloud(cloud, 0.1, std::nullopt, "cloud");
  EXPECT_EQ(cloud.width, 8u * 4u * 12u);
  for (auto it = scene.octree->begin_leafs(); it != scene.octree->end_leafs(); ++it) {
    if (!scene.octree->isNodeOccupied(*it)) continue;
    const octomap::OcTreeNode* n = back->octree->search(it.getCoordinate());
    ASSERT_NE(n, nullptr);
    EXPECT_TRUE(back->octree->isNodeOccupied(n));
  }
  EXPECT_EQ(sceneToCloud(*back, "world", ros::Time(1.0)).width, cloud.width);
  EXPECT_NEAR(back->bounds.min.x(), 0.6, 1e-6);
  EXPECT_NEAR(back->bounds.max.z(), 1.2, 1e-6);
}

TEST(RosMessages, MapCloudWithoutXyzIsAnInputError) {
  sensor_msgs::PointCloud2 cloud;
  EXPECT_THROW(sceneFromCloud(cloud, 0.1, std::nullopt, "cloud"), InputError);
  Scene scene;
  scene.octree = std::make_shared<octomap::OcTree>(0.1);
  scene.octree->updateNode(octomap::point3d(0.05f, 0.05f, 0.05f), true);
  EXPECT_THROW(sceneFromCloud(sceneToCloud(scene, "w", ros::Time(1.0)), 0.0, std::nullopt, "cloud"),
               InputError);
}

}  // namespace
}  // namespace morphplan::rosio
