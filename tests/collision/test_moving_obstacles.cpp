// MovingObstacleSet: the analytic body-to-primitive distance against an FCL oracle
// (fcl::distance / fcl::collide of the body cylinder and payload with the primitive at time t),
// its gradients in p, r and t against central finite differences, and the interval lower bound
// against the sampled minimum.
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "collision/moving_obstacles.h"

namespace morphplan {
namespace {

DynamicObstacle obstacle(DynamicObstacle::Shape shape, std::mt19937& rng) {
  std::uniform_real_distribution<double> size(0.1, 0.8), speed(-1.5, 1.5), pos(-1.0, 1.0);
  DynamicObstacle o;
  o.shape = shape;
  o.size = Eigen::Vector3d(size(rng), size(rng), size(rng));
  o.radius = 0.5 * size(rng);
  o.height = size(rng);
  o.motion.kind = ObstacleMotion::Kind::ConstantVelocity;
  o.motion.start = Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
  o.motion.velocity = Eigen::Vector3d(speed(rng), speed(rng), 0.3 * speed(rng));
  return o;
}

std::unique_ptr<fcl::CollisionGeometryd> fclShape(const DynamicObstacle& o) {
  switch (o.shape) {
    case DynamicObstacle::Shape::Box: return std::make_unique<fcl::Boxd>(o.size.x(), o.size.y(), o.size.z());
    case DynamicObstacle::Shape::Cylinder: return std::make_unique<fcl::Cylinderd>(o.radius, o.height);
    case DynamicObstacle::Shape::Sphere: return std::make_unique<fcl::Sphered>(o.radius);
  }
  return nullptr;
}

fcl::Transform3d at(const Eigen::Vector3d& c) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = c;
  return tf;
}

// The oracle: FCL distance (separated) or collision (touching) of each body part with the
// obstacle; returns the smallest distance, or -1 when any part collides.
double fclOracle(const BodyShape& body, const DynamicObstacle& o, const Eigen::Vector3d& p, double r,
                 double t) {
  const auto obs = fclShape(o);
  const fcl::Transform3d tfObs = at(o.centreAt(t));
  std::vector<std::pair<std::unique_ptr<fcl::CollisionGeometryd>, Eigen::Vector3d>> parts;
  parts.emplace_back(std::make_unique<fcl::Cylinderd>(r, body.height), p);
  if (body.payload) {
    const Payload& pl = *body.payload;
    if (pl.shape == Payload::Shape::Box)
      parts.emplace_back(std::make_unique<fcl::Boxd>(pl.size.x(), pl.size.y(), pl.size.z()), p + pl.offset);
    else
      parts.emplace_back(std::make_unique<fcl::Cylinderd>(0.5 * pl.size.x(), pl.size.z()), p + pl.offset);
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [shape, centre] : parts) {
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    fcl::collide(shape.get(), at(centre), obs.get(), tfObs, creq, cres);
    if (cres.isCollision()) return -1.0;
    fcl::DistanceRequestd dreq;
    dreq.gjk_solver_type = fcl::GST_INDEP;
    dreq.distance_tolerance = 1e-8;
    fcl::DistanceResultd dres;
    fcl::distance(shape.get(), at(centre), obs.get(), tfObs, dreq, dres);
    best = std::min(best, dres.min_distance);
  }
  return best;
}

BodyShape bodyWith(int payloadKind) {
  BodyShape b;
  b.height = 0.10;
  if (payloadKind == 1) b.payload = Payload{};
  if (payloadKind == 2) {
    Payload pl;
    pl.shape = Payload::Shape::Cylinder;
    pl.size = Eigen::Vector3d(0.12, 0.12, 0.3);
    b.payload = pl;
  }
  return b;
}

const DynamicObstacle::Shape kShapes[] = {DynamicObstacle::Shape::Box, DynamicObstacle::Shape::Cylinder,
                                          DynamicObstacle::Shape::Sphere};

TEST(MovingObstacles, DistanceMatchesFclOracle) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> pos(-1.2, 1.2), rad(0.13, 0.21), time(0.0, 2.0);
  int separated = 0, touching = 0;
  for (int payloadKind = 0; payloadKind < 3; ++payloadKind)
    for (const auto shape : kShapes)
      for (int i = 0; i < 300; ++i) {
        const BodyShape body = bodyWith(payloadKind);
        const DynamicObstacle o = obstacle(shape, rng);
        const MovingObstacleSet set({o}, body);
        const double t = time(rng), r = rad(rng);
        const Eigen::Vector3d p = o.centreAt(t) + Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
        const double ours = set.clearance(p, r, t);
        const double oracle = fclOracle(body, o, p, r, t);
        if (oracle < 0.0) {
          ++touching;
          EXPECT_LE(ours, 1e-9) << "FCL collides, analytic distance " << ours;
        } else {
          ++separated;
          EXPECT_NEAR(ours, oracle, 2e-4)
              << "shape " << static_cast<int>(shape) << " payload " << payloadKind;
        }
      }
  // Both branches were exercised.
  EXPECT_GT(separated, 500);
  EXPECT_GT(touching, 50);
}

TEST(MovingObstacles, GradientsMatchCentralDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), rad(0.13, 0.21), time(0.0, 2.0);
  const double h = 1e-6;
  for (int payloadKind = 0; payloadKind < 3; ++payloadKind)
    for (const auto shape : kShapes)
      for (int i = 0; i < 200; ++i) {
        std::vector<DynamicObstacle> obs{obstacle(shape, rng), obstacle(kShapes[i % 3], rng)};
        const MovingObstacleSet set(obs, bodyWith(payloadKind));
        const double t = time(rng), r = rad(rng);
        const Eigen::Vector3d p = obs[0].centreAt(t) + Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
        Eigen::Vector3d gP;
        double gR = 0.0, gT = 0.0;
        set.clearance(p, r, t, &gP, &gR, &gT);
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
          EXPECT_NEAR(gP[k], (set.clearance(p + e, r, t) - set.clearance(p - e, r, t)) / (2 * h), 1e-5);
        }
        EXPECT_NEAR(gR, (set.clearance(p, r + h, t) - set.clearance(p, r - h, t)) / (2 * h), 1e-5);
        EXPECT_NEAR(gT, (set.clearance(p, r, t + h) - set.clearance(p, r, t - h)) / (2 * h), 1e-5);
      }
}

TEST(MovingObstacles, LowerBoundHoldsOverTheInterval) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), rad(0.13, 0.21), time(0.0, 3.0), len(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    DynamicObstacle a = obstacle(kShapes[i % 3], rng);
    // Waypoints and bounces as well as constant velocity.
    DynamicObstacle b = obstacle(kShapes[(i + 1) % 3], rng);
    b.motion.kind = ObstacleMotion::Kind::Waypoints;
    b.motion.times = {0.0, 0.7, 1.5, 2.5};
    b.motion.points = {Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0.2),
                       Eigen::Vector3d(-0.5, 0.3, 0)};
    DynamicObstacle c = obstacle(kShapes[(i + 2) % 3], rng);
    c.motion.kind = ObstacleMotion::Kind::Bounce;
    c.motion.boxMin = Eigen::Vector3d(-1.2, -1.2, -1.2);
    c.motion.boxMax = Eigen::Vector3d(1.2, 1.2, 1.2);
    const MovingObstacleSet set({a, b, c}, bodyWith(i % 3));
    const double t0 = time(rng), t1 = t0 + len(rng), r = rad(rng);
    const Eigen::Vector3d p(pos(rng), pos(rng), pos(rng));
    const double bound = set.clearanceLowerBound(p, r, t0, t1);
    double sampled = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= 400; ++j)
      sampled = std::min(sampled, set.clearance(p, r, t0 + (t1 - t0) * j / 400.0));
    EXPECT_LE(bound, sampled + 1e-12);
    // Useful, not just -infinity: within the fastest obstacle's travel over the interval.
    const double vmax = std::max({a.maxSpeed(), b.maxSpeed(), c.maxSpeed()});
    EXPECT_GE(bound, sampled - vmax * (t1 - t0) - 1e-12);
  }
}

// clearance() evaluates the exact distance only for obstacles whose bounding-cylinder bound does
// not exceed the best so far: it must still return the plain minimum over the obstacles, with the
// lowest-index closest obstacle's gradients, with and without its buffer (up to 32 obstacles).
TEST(MovingObstacles, CulledMinimumIsThePlainMinimum) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), rad(0.13, 0.21), time(0.0, 3.0);
  std::uniform_int_distribution<int> count(1, 12);
  for (int i = 0; i < 600; ++i) {
    const int n = i % 50 == 0 ? 40 : count(rng);
    std::vector<DynamicObstacle> obstacles;
    for (int k = 0; k < n; ++k) {
      DynamicObstacle o = obstacle(kShapes[(i + k) % 3], rng);
      o.motion.start *= 3.0;
      if (k % 4 == 3) {
        o.motion.kind = ObstacleMotion::Kind::Bounce;
        o.motion.boxMin = Eigen::Vector3d(-3.0, -3.0, -1.5);
        o.motion.boxMax = Eigen::Vector3d(3.0, 3.0, 1.5);
      }
      obstacles.push_back(o);
    }
    const BodyShape body = bodyWith(i % 3);
    const MovingObstacleSet set(obstacles, body);
    const double t = time(rng), r = rad(rng);
    const Eigen::Vector3d p(pos(rng), pos(rng), 0.5 * pos(rng));
    double plain = std::numeric_limits<double>::infinity();
    std::size_t closest = 0;
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      const double value = set.obstacleClearance(k, p, r, t);
      if (value < plain) {
        plain = value;
        closest = k;
      }
    }
    Eigen::Vector3d g, gOne;
    double gR = 0.0, gT = 0.0, gROne = 0.0, gTOne = 0.0;
    ASSERT_EQ(set.clearance(p, r, t, &g, &gR, &gT), plain) << "case " << i << ", " << n << " obstacles";
    const MovingObstacleSet one({obstacles[closest]}, body);
    ASSERT_EQ(one.clearance(p, r, t, &gOne, &gROne, &gTOne), plain);
    EXPECT_EQ(g, gOne) << "case " << i;
    EXPECT_EQ(gR, gROne) << "case " << i;
    EXPECT_EQ(gT, gTOne) << "case " << i;
  }
}

TEST(MovingObstacles, EmptySetIsInfinitelyClear) {
  const MovingObstacleSet set({}, bodyWith(0));
  EXPECT_TRUE(set.empty());
  Eigen::Vector3d g = Eigen::Vector3d::Ones();
  EXPECT_EQ(set.clearance(Eigen::Vector3d::Zero(), 0.2, 0.0, &g), std::numeric_limits<double>::infinity());
  EXPECT_EQ(g, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace morphplan
