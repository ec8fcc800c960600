// MovingObstacleFclChecker against an analytic oracle: an upright cylinder body and a sphere,
// box or cylinder obstacle touch exactly when their closed sets meet, grown by the inflation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision/moving_obstacle_fcl.h"

namespace morphplan {
namespace {

DynamicObstacle moving(DynamicObstacle::Shape shape, const Eigen::Vector3d& start, const Eigen::Vector3d& v) {
  DynamicObstacle o;
  o.name = "o";
  o.shape = shape;
  o.radius = 0.2;
  o.height = 0.6;
  o.size = Eigen::Vector3d(0.3, 0.5, 0.4);
  o.motion.start = start;
  o.motion.velocity = v;
  return o;
}

// Distance between an upright cylinder (radius R, height h, centre c) and a point; the
// obstacle oracle below reduces every case to a point by Minkowski growth along the axes.
double cylinderPointDistance(const Eigen::Vector3d& c, double R, double h, const Eigen::Vector3d& q) {
  const double radial = std::max(std::hypot(q.x() - c.x(), q.y() - c.y()) - R, 0.0);
  const double axial = std::max(std::abs(q.z() - c.z()) - 0.5 * h, 0.0);
  return std::hypot(radial, axial);
}

TEST(MovingObstacleFcl, SphereContactMatchesTheAnalyticDistanceAtTheRightTime) {
  const DynamicObstacle o = moving(DynamicObstacle::Shape::Sphere, {0, 0, 1}, {1, 0.5, 0});
  BodyShape body;
  body.height = 0.1;
  const MovingObstacleFclChecker checker({o}, body);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.6, 0.6), time(0.0, 4.0), infl(0.0, 0.1);
  int contacts = 0, free = 0;
  for (int i = 0; i < 3000; ++i) {
    const double t = time(rng), inflation = i % 2 ? infl(rng) : 0.0;
    BodyPose pose;
    pose.radius = 0.17;
    pose.position = o.centreAt(t) + Eigen::Vector3d(u(rng), u(rng), 0.5 * u(rng));
    const double d = cylinderPointDistance(pose.position, pose.radius, body.height, o.centreAt(t));
    const double gap = d - (o.radius + inflation);
    if (std::abs(gap) < 1e-6) continue;  // FCL's tolerance
    const bool hit = static_cast<bool>(checker.firstContact(pose, t, inflation));
    EXPECT_EQ(hit, gap < 0) << "t " << t << " gap " << gap;
    (hit ? contacts : free)++;
  }
  EXPECT_GT(contacts, 300);
  EXPECT_GT(free, 300);
}

TEST(MovingObstacleFcl, BoxAndCylinderContactsMatchTheirExtents) {
  BodyShape body;
  body.height = 0.1;
  BodyPose pose;
  pose.radius = 0.1;
  for (const auto shape : {DynamicObstacle::Shape::Box, DynamicObstacle::Shape::Cylinder}) {
    const DynamicObstacle o = moving(shape, {1, 1, 1}, {0, 0, 0});
    const MovingObstacleFclChecker checker({o}, body);
    // Along +x: touching when the body's side reaches the obstacle's (half size 0.15 or 0.2).
    const double half = shape == DynamicObstacle::Shape::Box ? 0.15 : 0.2;
    pose.position = Eigen::Vector3d(1 + half + 0.1 + 0.01, 1, 1);
    EXPECT_FALSE(checker.firstContact(pose, 0.0));
    EXPECT_TRUE(checker.firstContact(pose, 0.0, 0.02));  // grown by more than the gap
    pose.position.x() -= 0.02;
    EXPECT_TRUE(checker.firstContact(pose, 0.0));
    // Above: half height 0.2 or 0.3, body half height 0.05.
    const double halfZ = shape == DynamicObstacle::Shape::Box ? 0.2 : 0.3;
    pose.position = Eigen::Vector3d(1, 1, 1 + halfZ + 0.05 + 0.01);
    EXPECT_FALSE(checker.firstContact(pose, 0.0));
    pose.position.z() -= 0.02;
    EXPECT_TRUE(checker.firstContact(pose, 0.0));
  }
}

TEST(MovingObstacleFcl, PayloadContactIsNamedAndBadPosesAreNeverFree) {
  BodyShape body;
  body.height = 0.1;
  Payload payload;
  payload.size = Eigen::Vector3d(0.1, 0.1, 0.1);
  payload.offset = Eigen::Vector3d(0, 0, -0.3);
  body.payload = payload;
  DynamicObstacle o = moving(DynamicObstacle::Shape::Sphere, {2, 1, 0.7}, {0, 0, 0});
  o.radius = 0.1;
  const MovingObstacleFclChecker checker({moving(DynamicObstacle::Shape::Sphere, {9, 9, 9}, {0, 0, 0}), o},
                                         body);
  BodyPose pose;
  pose.radius = 0.15;
  pose.position = Eigen::Vector3d(2, 1, 1.0);  // payload centre at z 0.7: inside the sphere
  const auto c = checker.firstContact(pose, 0.0);
  ASSERT_TRUE(c);
  EXPECT_EQ(c.obstacle, 1);
  EXPECT_TRUE(c.payload);
  pose.position.z() = 1.5;  // everything clear
  EXPECT_FALSE(checker.firstContact(pose, 0.0));
  pose.radius = std::nan("");
  EXPECT_TRUE(checker.firstContact(pose, 0.0));
  EXPECT_DOUBLE_EQ(checker.maxObstacleSpeed(), 0.0);
}

}  // namespace
}  // namespace morphplan
