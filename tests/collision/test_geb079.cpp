// The shipped real map (geb079, 0.08 m) through the field and the exact checker.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <random>

#include "collision/fcl_checker.h"
#include "collision/shape_clearance.h"
#include "collision_test_util.h"

namespace morphplan {
namespace {

class Geb079 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto tree = std::make_shared<octomap::OcTree>(test::geb079Path());
    double x0, y0, z0, x1, y1, z1;
    tree->getMetricMin(x0, y0, z0);
    tree->getMetricMax(x1, y1, z1);
    scene_ = new Scene(test::octreeScene(tree, {x0, y0, z0}, {x1, y1, z1}));
    scene_->name = "geb079";
    field_ = new DistanceFieldPtr(DistanceField::fromScene(*scene_));
  }
  static void TearDownTestSuite() {
    delete field_;
    delete scene_;
  }
  static bool octreeOccupied(const Eigen::Vector3d& p) {
    const auto* node = scene_->octree->search(p.x(), p.y(), p.z());
    return node && scene_->octree->isNodeOccupied(node);
  }
  static Scene* scene_;
  static DistanceFieldPtr* field_;
};
Scene* Geb079::scene_ = nullptr;
DistanceFieldPtr* Geb079::field_ = nullptr;

TEST_F(Geb079, LoadsIntoFieldAndChecker) {
  EXPECT_DOUBLE_EQ(scene_->resolution, 0.08);
  EXPECT_NEAR(scene_->bounds.size().x(), 39.0, 0.5);
  // Every occupied leaf of the map is an occupied voxel of the field (leaves may be coarse).
  EXPECT_GE((*field_)->occupiedVoxelCount(), 143729u);
}

TEST_F(Geb079, KnownPointsAreClassifiedRight) {
  // A wall voxel of the map and a point in the middle of a corridor.
  const Eigen::Vector3d wall(-2.52, -6.92, 1.16), corridor(10.0, 0.0, 1.2);
  ASSERT_TRUE(octreeOccupied(wall));
  ASSERT_FALSE(octreeOccupied(corridor));
  EXPECT_LT((*field_)->distance(wall), 0.0);
  EXPECT_GT((*field_)->distance(corridor), 0.3);

  const FclCollisionChecker checker(*scene_, BodyShape{});
  BodyPose pose;
  pose.radius = 0.131;
  pose.position = wall;
  EXPECT_TRUE(checker.inCollision(pose));
  pose.position = corridor;
  EXPECT_FALSE(checker.inCollision(pose));
  const ShapeClearance clearance(*field_, BodyShape{});
  EXPECT_GT(clearance.clearance(corridor, 0.131), 0.2);
  // Sampled with cap centres, the body around the wall voxel is in collision too.
  BodySampling caps;
  caps.capRings = 3;
  EXPECT_LT(ShapeClearance(*field_, BodyShape{}, caps).clearance(wall, 0.131), 0.0);
}

TEST_F(Geb079, FieldAndCheckerAgreeAwayFromTheBoundary) {
  BodySampling dense;
  dense.nTheta = 32;
  dense.nL = 4;
  dense.capRings = 4;
  ShapeClearance clearance(*field_, BodyShape{}, dense);
  clearance.setSkipMargin(std::numeric_limits<double>::infinity());
  const FclCollisionChecker checker(*scene_, BodyShape{});
  std::mt19937 rng(3);
  const Eigen::Vector3d lo = scene_->bounds.min.array() + 0.4, hi = scene_->bounds.max.array() - 0.4;
  std::uniform_real_distribution<double> u(0.0, 1.0), ur(0.131, 0.211);
  int free = 0, hit = 0;
  for (int i = 0; i < 40000 && (free < 150 || hit < 60); ++i) {
    BodyPose pose;
    pose.position = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    pose.radius = ur(rng);
    pose.rotation = Eigen::AngleAxisd(6.0 * u(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                    Eigen::AngleAxisd(0.5 * (u(rng) - 0.5), Eigen::Vector3d::UnitX()).toRotationMatrix();
    const double d = clearance.evaluate(pose.position, pose.radius, pose.rotation).clearance;
    if (std::abs(d) <= scene_->resolution || d > 0.6) continue;  // boundary band; far free space is cheap
    const bool collides = checker.inCollision(pose);
    EXPECT_EQ(collides, d < 0) << "clearance " << d << " at " << pose.position.transpose();
    (collides ? hit : free)++;
  }
  EXPECT_GE(free, 150);
  EXPECT_GE(hit, 50);
}

}  // namespace
}  // namespace morphplan
