// FclCollisionChecker: verdicts on known geometry, bounds, payload, thresholds, agreement
// with the distance field away from the boundary band.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <random>

#include "collision/fcl_checker.h"
#include "collision/shape_clearance.h"
#include "collision_test_util.h"

namespace morphplan {
namespace {

BodyPose pose(const Eigen::Vector3d& p, double r, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  BodyPose b;
  b.position = p;
  b.radius = r;
  b.rotation = R;
  return b;
}

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(FclChecker, CylinderVerdictsFollowTheRadius) {
  const Scene scene = test::roomScene();  // wall face at x = 2.0
  const FclCollisionChecker checker(scene, BodyShape{});
  EXPECT_FALSE(checker.inCollision(pose({1.0, 1.0, 1.0}, 0.211)));
  // The same checker alternating radii: the per-query cylinder must not keep a stale size.
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(checker.inCollision(pose({1.85, 1.0, 1.0}, 0.211)));
    EXPECT_FALSE(checker.inCollision(pose({1.85, 1.0, 1.0}, 0.131)));
  }
  // Just clear and just touching the wall.
  EXPECT_FALSE(checker.inCollision(pose({1.78, 1.0, 1.0}, 0.211)));
  EXPECT_TRUE(checker.inCollision(pose({1.80, 1.0, 1.0}, 0.211)));
}

TEST(FclChecker, AttitudeMatters) {
  const Scene scene = test::roomScene();  // floor top at z = 0.2
  const FclCollisionChecker checker(scene, BodyShape{});
  const Eigen::Vector3d p(1.0, 1.0, 0.3);
  EXPECT_FALSE(checker.inCollision(pose(p, 0.2)));                          // bottom at 0.25
  EXPECT_TRUE(checker.inCollision(pose(p, 0.2, rpy(0.0, M_PI / 2, 0.0))));  // on its side: reaches 0.1
}

TEST(FclChecker, LeavingTheBoundsIsACollision) {
  const Scene scene = test::roomScene();  // bounds [0,4] x [0,4] x [0,2]
  const FclCollisionChecker checker(scene, BodyShape{});
  EXPECT_TRUE(checker.inCollision(pose({0.15, 1.0, 1.0}, 0.211)));  // pokes out through x = 0
  EXPECT_FALSE(checker.inCollision(pose({0.25, 1.0, 1.0}, 0.211)));
  EXPECT_TRUE(checker.inCollision(pose({1.0, 1.0, 1.97}, 0.131)));  // through the top
  EXPECT_TRUE(checker.inCollision(pose({9.0, 1.0, 1.0}, 0.131)));   // far outside, in unknown space
  EXPECT_TRUE(checker.inCollision(pose({std::nan(""), 1.0, 1.0}, 0.131)));
  // Tilted: the exact AABB of the tilted cylinder decides.
  EXPECT_TRUE(checker.inCollision(pose({1.0, 1.0, 1.85}, 0.2, rpy(M_PI / 2, 0.0, 0.0))));
}

TEST(FclChecker, DetectsPayloadOnlyCollision) {
  const Scene scene = test::roomScene();
  BodyShape loaded;
  loaded.payload = Payload{};  // 0.2 x 0.2 x 0.4 box centred 0.1 m below the body origin
  const FclCollisionChecker withPayload(scene, loaded);
  const FclCollisionChecker bare(scene, BodyShape{});
  const BodyPose low = pose({1.0, 1.0, 0.45}, 0.2);  // cylinder bottom 0.40, payload bottom 0.15
  EXPECT_FALSE(bare.inCollision(low));
  EXPECT_TRUE(withPayload.inCollision(low));
  EXPECT_TRUE(withPayload.payloadInCollision(low));
  EXPECT_FALSE(bare.payloadInCollision(low));
  EXPECT_FALSE(withPayload.inCollision(pose({1.0, 1.0, 0.55}, 0.2)));  // payload bottom 0.25

  std::vector<BodyPose> descent;
  for (int k = 0; k < 10; ++k) descent.push_back(pose({1.0, 1.0, 0.82 - 0.05 * k}, 0.2));
  const SweepCheckResult sweep = withPayload.checkSequence(descent);
  EXPECT_FALSE(sweep.collisionFree);
  EXPECT_TRUE(sweep.payloadCollided);
  EXPECT_EQ(sweep.firstCollision, 7u);  // z = 0.47: payload bottom at 0.17, below the floor top
  EXPECT_EQ(sweep.checked, sweep.firstCollision + 1);
  const SweepCheckResult bareSweep = bare.checkSequence(descent);
  EXPECT_TRUE(bareSweep.collisionFree);
  EXPECT_EQ(bareSweep.checked, descent.size());
}

TEST(FclChecker, OccupancyThresholdAgreesWithTheField) {
  for (const double threshold : {0.7, 0.3}) {
    auto tree = std::make_shared<octomap::OcTree>(0.1);
    tree->setOccupancyThres(threshold);
    // Two lone voxels, one at p = 0.6 and one at p = 0.4.
    tree->setNodeValue(octomap::point3d(1.05, 1.05, 1.05), octomap::logodds(0.6f));
    tree->setNodeValue(octomap::point3d(2.55, 1.05, 1.05), octomap::logodds(0.4f));
    const Scene scene = test::octreeScene(tree, {0, 0, 0}, {4, 4, 2});
    const auto field = DistanceField::fromScene(scene);
    const FclCollisionChecker checker(scene, BodyShape{});
    const bool sixOccupied = 0.6 >= threshold, fourOccupied = 0.4 >= threshold;
    EXPECT_EQ(field->distance({1.05, 1.05, 1.05}) < 0, sixOccupied) << threshold;
    EXPECT_EQ(field->distance({2.55, 1.05, 1.05}) < 0, fourOccupied) << threshold;
    // A body around each voxel (the voxel is on the cylinder's axis, inside the solid).
    EXPECT_EQ(checker.inCollision(pose({1.05, 1.05, 1.05}, 0.15)), sixOccupied) << threshold;
    EXPECT_EQ(checker.inCollision(pose({2.55, 1.05, 1.05}, 0.15)), fourOccupied) << threshold;
  }
}

// Random poses: wherever the densely sampled clearance is more than one voxel from zero, the
// exact checker must give the same verdict.
void checkAgreement(const Scene& scene, std::optional<Payload> payload, std::uint32_t seed) {
  BodyShape shape;
  shape.payload = payload;
  BodySampling dense;
  dense.nTheta = 32;
  dense.nL = 4;
  dense.capRings = 4;
  dense.payloadSpacing = 0.025;
  ShapeClearance clearance(DistanceField::fromScene(scene), shape, dense);
  clearance.setSkipMargin(std::numeric_limits<double>::infinity());
  const FclCollisionChecker checker(scene, shape);
  const double band = scene.resolution;
  std::mt19937 rng(seed);
  const Eigen::Vector3d lo = scene.bounds.min.array() + 0.5, hi = scene.bounds.max.array() - 0.5;
  std::uniform_real_distribution<double> u(0.0, 1.0), ur(0.131, 0.211), ua(-0.5, 0.5);
  int free = 0, colliding = 0;
  for (int i = 0; i < 1500; ++i) {
    const Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const double r = ur(rng);
    const Eigen::Matrix3d R = rpy(ua(rng), ua(rng), 6 * ua(rng));
    const double d = clearance.evaluate(p, r, R).clearance;
    if (std::abs(d) <= band) continue;
    const bool hit = checker.inCollision(pose(p, r, R));
    EXPECT_EQ(hit, d < 0) << "clearance " << d << " at " << p.transpose() << " r " << r;
    (hit ? colliding : free)++;
  }
  EXPECT_GT(free, 100);
  EXPECT_GT(colliding, 50);
}

TEST(FclChecker, AgreesWithFieldAwayFromTheBoundary) {
  // Room plus scattered boxes, so that plenty of random poses are inside obstacles.
  Scene scene = test::roomScene();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.3, 3.7), uz(0.3, 1.7), us(0.1, 0.5);
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d lo(u(rng), u(rng), uz(rng));
    test::addBox(*scene.octree, lo, lo + Eigen::Vector3d(us(rng), us(rng), us(rng)));
  }
  checkAgreement(scene, std::nullopt, 21);
  checkAgreement(scene, Payload{}, 22);
}

}  // namespace
}  // namespace morphplan

namespace morphplan {
namespace {

TEST(FclChecker, InvalidPosesCountAsCollisions) {
  const Scene scene = test::roomScene();
  const FclCollisionChecker checker(scene, BodyShape{});
  BodyPose p;
  p.position = Eigen::Vector3d(1.0, 1.0, 1.0);
  p.radius = 0.15;
  EXPECT_FALSE(checker.inCollision(p));
  p.radius = 0.0;
  EXPECT_TRUE(checker.inCollision(p));
  p.radius = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(checker.inCollision(p));
  p.radius = 0.15;
  p.rotation(0, 0) = std::nan("");
  EXPECT_TRUE(checker.inCollision(p));
  EXPECT_FALSE(checker.checkSequence({p}).collisionFree);
}

}  // namespace
}  // namespace morphplan
