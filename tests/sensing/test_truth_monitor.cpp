// The truth monitor: exact FCL of the body and payload against the true scene, and the minimum
// true clearance, checked against the analytic distance to a wall face.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "pipeline/truth_monitor.h"
#include "tests/factory/built_scenes.h"
#include "tests/factory/presets.h"

namespace morphplan {
namespace {

// A wall x in [3.0, 3.2] over the whole cross-section and a low block (top z = 0.5) at
// x in [1.0, 1.6], y in [1.0, 1.6]; 0.05 m, bounds [0, 6] x [-3, 3] x [0, 2].
ScenePtr truthScene() {
  return test::sceneFromPrimitives(
      "truth", {test::box({3.1, 0.0, 1.0}, {0.2, 6.0, 2.0}), test::box({1.3, 1.3, 0.25}, {0.6, 0.6, 0.5})},
      test::wallBounds(), 0.05);
}

const Eigen::Quaterniond kUpright = Eigen::Quaterniond::Identity();

TEST(TruthMonitor, APoseThroughTheWallCollidesAndOneInFreeSpaceDoesNot) {
  const RobotModelPtr robot = test::testRobot();
  TruthMonitor monitor(truthScene(), robot, std::nullopt);
  const double r = robot->maxRadius();
  EXPECT_FALSE(monitor.check(0.0, {1.5, -1.0, 1.0}, kUpright, r).has_value());
  const std::optional<TruthCollision> hit = monitor.check(0.5, {3.1, 0.0, 1.0}, kUpright, r);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->timeS, 0.5);
  EXPECT_EQ(hit->position, Eigen::Vector3d(3.1, 0.0, 1.0));
  EXPECT_EQ(hit->radius, r);
  EXPECT_FALSE(hit->payload);
  EXPECT_LE(monitor.minimumClearanceM(), 0.0);
  EXPECT_EQ(monitor.checkedPoses(), 2u);
  EXPECT_EQ(monitor.collidingPoses(), 1u);
}

TEST(TruthMonitor, ClearanceIsTheDistanceToTheWallFace) {
  const RobotModelPtr robot = test::testRobot();
  TruthMonitor monitor(truthScene(), robot, std::nullopt);
  const double r = robot->minRadius();
  double expectedMin = std::numeric_limits<double>::infinity();
  for (const double x : {1.9, 2.2, 2.5}) {
    const Eigen::Vector3d p(x, -1.5, 1.0);  // nearest obstacle: the face x = 3 straight ahead
    const double expected = 3.0 - (x + r);
    EXPECT_NEAR(monitor.clearance(p, kUpright, r), expected, 5e-3) << x;
    EXPECT_FALSE(monitor.check(0.0, p, kUpright, r).has_value());
    expectedMin = std::min(expectedMin, expected);
  }
  EXPECT_NEAR(monitor.minimumClearanceM(), expectedMin, 5e-3);
  // Tilting the body 30 deg about y brings its rim nearer: cos(30) r + sin(30) h / 2 ahead.
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()));
  const double reach = std::cos(M_PI / 6) * r + std::sin(M_PI / 6) * 0.5 * robot->height();
  EXPECT_NEAR(monitor.clearance({2.5, -1.5, 1.0}, tilt, r), 3.0 - 2.5 - reach, 0.01);
}

TEST(TruthMonitor, FclAndClearanceAgreeAlongAnApproach) {
  const RobotModelPtr robot = test::testRobot();
  TruthMonitor monitor(truthScene(), robot, std::nullopt);
  const double r = 0.17;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  int collided = 0, clear = 0;
  for (double x = 2.4; x <= 3.3; x += 0.013) {
    const Eigen::Vector3d p(x, -0.7, 1.1);
    const double d = monitor.clearance(p, q, r);
    const bool hit = monitor.check(0.0, p, q, r).has_value();
    if (d > 0.02) {
      EXPECT_FALSE(hit) << x;
    }
    if (d < -0.02) {
      EXPECT_TRUE(hit) << x;
    }
    (hit ? collided : clear) += 1;
  }
  EXPECT_GT(collided, 0);
  EXPECT_GT(clear, 0);
}

TEST(TruthMonitor, ThePayloadHangsIntoALowBlockTheCylinderClears) {
  const RobotModelPtr robot = test::testRobot();
  Payload payload;  // 0.2 x 0.2 x 0.4 box, centre 0.1 m below the body origin: its bottom is 0.3 m down
  const ScenePtr scene = truthScene();
  TruthMonitor bare(scene, robot, std::nullopt), carrying(scene, robot, payload);
  const Eigen::Vector3d above(1.3, 1.3,
                              0.7);  // cylinder bottom 0.65 m, payload bottom 0.4 m; block top 0.5 m
  const double r = robot->minRadius();
  EXPECT_FALSE(bare.check(1.0, above, kUpright, r).has_value());
  EXPECT_GT(bare.minimumClearanceM(), 0.1);
  const std::optional<TruthCollision> hit = carrying.check(1.0, above, kUpright, r);
  ASSERT_TRUE(hit.has_value());
  EXPECT_TRUE(hit->payload);
  EXPECT_LE(carrying.minimumClearanceM(), 0.0);
  // Higher up the payload clears too.
  EXPECT_FALSE(carrying.check(2.0, {1.3, 1.3, 1.0}, kUpright, r).has_value());
}

}  // namespace
}  // namespace morphplan
