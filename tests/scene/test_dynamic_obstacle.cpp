// DynamicObstacle's motion laws against independent oracles: finite differences of centreAt for
// velocityAt, a step-by-step reflecting simulation for bounce, sampled speeds for maxSpeed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/dynamic_obstacle.h"
#include "core/errors.h"

namespace morphplan {
namespace {

DynamicObstacle sphere(ObstacleMotion motion) {
  DynamicObstacle o;
  o.name = "s";
  o.radius = 0.3;
  o.motion = std::move(motion);
  return o;
}

ObstacleMotion constantVelocity(const Eigen::Vector3d& start, const Eigen::Vector3d& v) {
  ObstacleMotion m;
  m.start = start;
  m.velocity = v;
  return m;
}

ObstacleMotion waypoints(std::vector<double> times, std::vector<Eigen::Vector3d> points) {
  ObstacleMotion m;
  m.kind = ObstacleMotion::Kind::Waypoints;
  m.times = std::move(times);
  m.points = std::move(points);
  return m;
}

ObstacleMotion bounce(const Eigen::Vector3d& start, const Eigen::Vector3d& v, const Eigen::Vector3d& lo,
                      const Eigen::Vector3d& hi) {
  ObstacleMotion m = constantVelocity(start, v);
  m.kind = ObstacleMotion::Kind::Bounce;
  m.boxMin = lo;
  m.boxMax = hi;
  return m;
}

// Central difference of centreAt away from kinks: must equal velocityAt.
void expectVelocityIsDerivative(const DynamicObstacle& o, double t) {
  const double h = 1e-6;
  const Eigen::Vector3d fd = (o.centreAt(t + h) - o.centreAt(t - h)) / (2 * h);
  EXPECT_LT((fd - o.velocityAt(t)).norm(), 1e-6) << "t = " << t;
}

TEST(DynamicObstacle, ConstantVelocityIsAStraightLine) {
  const DynamicObstacle o = sphere(constantVelocity({1, 2, 3}, {0.5, -1, 0.25}));
  for (double t : {-1.0, 0.0, 0.7, 10.0}) {
    EXPECT_LT((o.centreAt(t) - Eigen::Vector3d(1 + 0.5 * t, 2 - t, 3 + 0.25 * t)).norm(), 1e-12);
    expectVelocityIsDerivative(o, t);
  }
  EXPECT_DOUBLE_EQ(o.maxSpeed(), std::sqrt(0.25 + 1 + 0.0625));
}

TEST(DynamicObstacle, WaypointsInterpolateAndHoldAtTheEnds) {
  const DynamicObstacle o = sphere(waypoints({1, 3, 4}, {{0, 0, 1}, {2, 0, 1}, {2, 3, 1}}));
  EXPECT_EQ(o.centreAt(0.0), Eigen::Vector3d(0, 0, 1));  // held before the first time
  EXPECT_EQ(o.centreAt(9.0), Eigen::Vector3d(2, 3, 1));  // and after the last
  EXPECT_LT((o.centreAt(2.0) - Eigen::Vector3d(1, 0, 1)).norm(), 1e-12);
  EXPECT_LT((o.centreAt(3.5) - Eigen::Vector3d(2, 1.5, 1)).norm(), 1e-12);
  EXPECT_EQ(o.velocityAt(0.5), Eigen::Vector3d::Zero());
  EXPECT_EQ(o.velocityAt(5.0), Eigen::Vector3d::Zero());
  for (double t : {1.5, 2.9, 3.2, 3.9}) expectVelocityIsDerivative(o, t);
  // Right-hand derivative at the corner: the second segment's velocity.
  EXPECT_LT((o.velocityAt(3.0) - Eigen::Vector3d(0, 3, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(o.maxSpeed(), 3.0);  // segment 2: 3 m in 1 s
  // Continuity at every waypoint.
  for (double t : {1.0, 3.0, 4.0}) EXPECT_LT((o.centreAt(t - 1e-9) - o.centreAt(t + 1e-9)).norm(), 1e-8);
}

TEST(DynamicObstacle, SingleWaypointStandsStill) {
  const DynamicObstacle o = sphere(waypoints({2}, {{1, 1, 1}}));
  EXPECT_EQ(o.centreAt(0.0), Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(o.centreAt(5.0), Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(o.velocityAt(2.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(o.maxSpeed(), 0.0);
}

// Oracle: small Euler steps with the velocity component flipped whenever a face is crossed
// (the crossing mirrored back inside), which is what a specular bounce is.
Eigen::Vector3d simulateBounce(const ObstacleMotion& m, double t, Eigen::Vector3d* velocity) {
  Eigen::Vector3d c = m.start, v = m.velocity;
  const int steps = 200000;
  const double dt = t / steps;
  for (int i = 0; i < steps; ++i) {
    c += v * dt;
    for (int k = 0; k < 3; ++k) {
      if (c[k] > m.boxMax[k]) {
        c[k] = 2 * m.boxMax[k] - c[k];
        v[k] = -v[k];
      } else if (c[k] < m.boxMin[k]) {
        c[k] = 2 * m.boxMin[k] - c[k];
        v[k] = -v[k];
      }
    }
  }
  *velocity = v;
  return c;
}

TEST(DynamicObstacle, BounceMatchesAReflectingSimulation) {
  const ObstacleMotion m = bounce({1, 1, 1}, {1.3, -0.7, 0.2}, {0, 0, 0.5}, {2, 3, 1.5});
  const DynamicObstacle o = sphere(m);
  for (double t : {0.3, 1.1, 2.9, 7.45, 13.0}) {
    Eigen::Vector3d v;
    const Eigen::Vector3d c = simulateBounce(m, t, &v);
    EXPECT_LT((o.centreAt(t) - c).norm(), 1e-4) << "t = " << t;
    EXPECT_LT((o.velocityAt(t) - v).norm(), 1e-12) << "t = " << t;
    expectVelocityIsDerivative(o, t);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(o.centreAt(t)[k], m.boxMin[k]);
      EXPECT_LE(o.centreAt(t)[k], m.boxMax[k]);
    }
  }
  EXPECT_DOUBLE_EQ(o.maxSpeed(), m.velocity.norm());
}

// Regression: at the instant the centre touches a face the velocity is the right-hand
// derivative (already reflected), for both directions of travel.
TEST(DynamicObstacle, BounceVelocityAtAFaceIsTheReflectedOne) {
  const DynamicObstacle up = sphere(bounce({0, 0, 0}, {1, 0, 0}, {0, -1, -1}, {2, 1, 1}));
  EXPECT_DOUBLE_EQ(up.centreAt(2.0).x(), 2.0);
  EXPECT_DOUBLE_EQ(up.velocityAt(2.0).x(), -1.0);  // leaving the max face
  EXPECT_DOUBLE_EQ(up.velocityAt(4.0).x(), 1.0);   // leaving the min face
  const DynamicObstacle down = sphere(bounce({2, 0, 0}, {-1, 0, 0}, {0, -1, -1}, {2, 1, 1}));
  EXPECT_DOUBLE_EQ(down.centreAt(2.0).x(), 0.0);
  EXPECT_DOUBLE_EQ(down.velocityAt(2.0).x(), 1.0);
  EXPECT_DOUBLE_EQ(down.velocityAt(4.0).x(), -1.0);
  EXPECT_DOUBLE_EQ(down.velocityAt(0.0).x(), -1.0);  // starting on the max face, moving in
}

TEST(DynamicObstacle, BounceInAFlatBoxStaysOnTheFlatAxis) {
  const DynamicObstacle o = sphere(bounce({0, 1, 1}, {1, 0.5, 0}, {0, 1, 1}, {2, 1, 1}));
  EXPECT_DOUBLE_EQ(o.centreAt(3.0).y(), 1.0);
  EXPECT_EQ(o.velocityAt(3.0).y(), 0.0);
  EXPECT_GE(o.maxSpeed(), o.velocityAt(3.0).norm());
}

TEST(DynamicObstacle, MaxSpeedBoundsEverySampledSpeed) {
  const DynamicObstacle w = sphere(waypoints({0, 1, 1.5, 4}, {{0, 0, 0}, {1, 1, 0}, {1, 1, 2}, {0, 0, 0}}));
  const DynamicObstacle b = sphere(bounce({0.5, 0.5, 0.5}, {3, -2, 1}, {0, 0, 0}, {1, 1, 1}));
  for (const auto* o : {&w, &b}) {
    double sampled = 0.0;
    for (double t = -1.0; t < 6.0; t += 1e-3) sampled = std::max(sampled, o->velocityAt(t).norm());
    EXPECT_GE(o->maxSpeed() + 1e-12, sampled);
    EXPECT_NEAR(o->maxSpeed(), sampled, 1e-9);  // and is attained
  }
}

TEST(DynamicObstacle, BoundingRadiusContainsTheShape) {
  DynamicObstacle box = sphere(constantVelocity({0, 0, 0}, {0, 0, 0}));
  box.shape = DynamicObstacle::Shape::Box;
  box.size = {0.4, 0.6, 1.2};
  EXPECT_DOUBLE_EQ(box.boundingRadius(), Eigen::Vector3d(0.2, 0.3, 0.6).norm());  // the corner
  DynamicObstacle cyl = box;
  cyl.shape = DynamicObstacle::Shape::Cylinder;
  cyl.radius = 0.3;
  cyl.height = 0.8;
  EXPECT_DOUBLE_EQ(cyl.boundingRadius(), 0.5);  // rim: hypot(0.3, 0.4)
  EXPECT_DOUBLE_EQ(sphere(box.motion).boundingRadius(), 0.3);
}

void expectInvalid(const DynamicObstacle& o, const std::string& key) {
  try {
    o.validate("obs");
    ADD_FAILURE() << "accepted, expected an error naming " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "obs" + key) << e.what();
  }
}

TEST(DynamicObstacle, ValidateNamesTheYamlKey) {
  DynamicObstacle o = sphere(constantVelocity({0, 0, 0}, {1, 0, 0}));
  EXPECT_NO_THROW(o.validate("obs"));
  o.radius = -0.1;
  expectInvalid(o, ".radius_m");
  o.radius = 0.2;
  o.shape = DynamicObstacle::Shape::Cylinder;
  expectInvalid(o, ".height_m");
  o.shape = DynamicObstacle::Shape::Box;
  o.size = {0.2, 0.0, 0.2};
  expectInvalid(o, ".size_m");
  o = sphere(constantVelocity({0, 0, 0}, {NAN, 0, 0}));
  expectInvalid(o, ".motion.constant_velocity.velocity_mps");
  expectInvalid(sphere(waypoints({0, 1, 1}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}})), ".motion.waypoints[2].t_s");
  expectInvalid(sphere(waypoints({0, 1}, {{0, 0, 0}})), ".motion.waypoints");
  expectInvalid(sphere(bounce({3, 0, 0}, {1, 0, 0}, {0, 0, 0}, {2, 1, 1})), ".motion.bounce.box_min");
  expectInvalid(sphere(bounce({1, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 1})), ".motion.bounce.box_min");
}

}  // namespace
}  // namespace morphplan
