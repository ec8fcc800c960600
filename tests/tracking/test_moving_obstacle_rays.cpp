// Ray against moving primitives (sim/moving_obstacle_rays.*): the analytic distance against
// brute-force marching with an independent inside test, and against FCL (a thin capsule along
// the ray up to just short of the hit is free, the hit point is on the surface, a missing ray's
// whole segment is free); the sensor keeps moving returns apart and the nearest surface wins.
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <memory>
#include <random>

#include "sim/moving_obstacle_rays.h"
#include "tests/factory/built_scenes.h"
#include "tests/sensing/sensing_test_util.h"

namespace morphplan {
namespace {

DynamicObstacle makeShape(DynamicObstacle::Shape shape, const Eigen::Vector3d& start,
                          const Eigen::Vector3d& v) {
  DynamicObstacle o;
  o.shape = shape;
  o.radius = 0.4;
  o.height = 1.2;
  o.size = Eigen::Vector3d(0.6, 0.9, 1.1);
  o.motion.start = start;
  o.motion.velocity = v;
  return o;
}

// Independent inside test (not the slab/quadratic code under test).
bool insideShape(const DynamicObstacle& o, const Eigen::Vector3d& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d e = p - c;
  switch (o.shape) {
    case DynamicObstacle::Shape::Sphere: return e.norm() <= o.radius;
    case DynamicObstacle::Shape::Cylinder:
      return std::hypot(e.x(), e.y()) <= o.radius && std::abs(e.z()) <= 0.5 * o.height;
    case DynamicObstacle::Shape::Box:
      return std::abs(e.x()) <= 0.5 * o.size.x() && std::abs(e.y()) <= 0.5 * o.size.y() &&
             std::abs(e.z()) <= 0.5 * o.size.z();
  }
  return false;
}

std::shared_ptr<fcl::CollisionGeometryd> fclShape(const DynamicObstacle& o) {
  switch (o.shape) {
    case DynamicObstacle::Shape::Sphere: return std::make_shared<fcl::Sphered>(o.radius);
    case DynamicObstacle::Shape::Cylinder: return std::make_shared<fcl::Cylinderd>(o.radius, o.height);
    case DynamicObstacle::Shape::Box: return std::make_shared<fcl::Boxd>(o.size);
  }
  return nullptr;
}

// A thin capsule on the segment [a, b].
fcl::CollisionObjectd segmentObject(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double length = (b - a).norm();
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a).normalized()).toRotationMatrix();
  tf.translation() = 0.5 * (a + b);
  return fcl::CollisionObjectd(std::make_shared<fcl::Capsuled>(1e-6, length), tf);
}

bool fclCollides(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

double fclDistance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return fcl::distance(&a, &b, request, result);
}

struct RandomRay {
  Eigen::Vector3d origin, direction;
};

// Rays from a shell 1-5 m around the centre, aimed near it (about half hit).
RandomRay randomRay(std::mt19937_64& rng, const Eigen::Vector3d& centre) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector3d offset(u(rng), u(rng), u(rng));
  offset = offset.normalized() * (1.0 + 2.0 * (u(rng) + 1.0));
  const Eigen::Vector3d aim = centre + 0.8 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return {centre + offset, (aim - centre - offset).normalized()};
}

const DynamicObstacle::Shape kShapes[] = {DynamicObstacle::Shape::Sphere, DynamicObstacle::Shape::Cylinder,
                                          DynamicObstacle::Shape::Box};

TEST(MovingObstacleRays, AnalyticDistanceMatchesBruteForceMarching) {
  std::mt19937_64 rng(17);
  const double ds = 1e-3, maxRange = 8.0, t = 1.7;
  for (const auto shape : kShapes) {
    const DynamicObstacle o =
        makeShape(shape, Eigen::Vector3d(1.0, -2.0, 1.5), Eigen::Vector3d(0.8, 0.5, -0.2));
    const Eigen::Vector3d c = o.centreAt(t);
    int hits = 0;
    for (int k = 0; k < 300; ++k) {
      const RandomRay r = randomRay(rng, c);
      const std::optional<double> d = rayHitDistance(o, r.origin, r.direction, maxRange, t);
      std::optional<double> marched;
      for (double s = 0.0; s <= maxRange && !marched; s += ds)
        if (insideShape(o, c, r.origin + s * r.direction)) marched = s;
      if (marched) {
        ASSERT_TRUE(d) << "ray " << k;
        EXPECT_LE(*d, *marched + 1e-9);
        EXPECT_GE(*d, *marched - ds - 1e-9);
        ++hits;
      } else if (d) {
        // A graze shorter than the march step: the chord inside must be shorter than it.
        const auto in = lineInterval(o, c, r.origin, r.direction);
        ASSERT_TRUE(in);
        EXPECT_LT(in->exit - in->entry, ds) << "ray " << k;
      }
    }
    EXPECT_GT(hits, 60);  // the rays exercise hits as well as misses
    EXPECT_LT(hits, 290);
  }
}

TEST(MovingObstacleRays, AnalyticDistanceAgreesWithFcl) {
  std::mt19937_64 rng(29);
  const double maxRange = 8.0, t = 0.6, eps = 1e-3;
  for (const auto shape : kShapes) {
    const DynamicObstacle o =
        makeShape(shape, Eigen::Vector3d(-1.0, 0.5, 2.0), Eigen::Vector3d(-0.3, 1.2, 0.1));
    const Eigen::Vector3d c = o.centreAt(t);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = c;
    const fcl::CollisionObjectd body(fclShape(o), tf);
    for (int k = 0; k < 200; ++k) {
      const RandomRay r = randomRay(rng, c);
      const std::optional<double> d = rayHitDistance(o, r.origin, r.direction, maxRange, t);
      if (!d) {
        const auto seg = segmentObject(r.origin, r.origin + maxRange * r.direction);
        EXPECT_FALSE(fclCollides(seg, body)) << "ray " << k << " missed but FCL finds contact";
        continue;
      }
      ASSERT_GT(*d, eps);  // the origins are outside the shapes
      const auto before = segmentObject(r.origin, r.origin + (*d - eps) * r.direction);
      EXPECT_FALSE(fclCollides(before, body)) << "ray " << k << ": contact before the analytic hit";
      const auto past = segmentObject(r.origin, r.origin + (*d + eps) * r.direction);
      EXPECT_TRUE(fclCollides(past, body)) << "ray " << k << ": no contact just past the analytic hit";
      // Just short of the hit the ray is outside but within eps of the surface.
      fcl::Transform3d pt = fcl::Transform3d::Identity();
      pt.translation() = r.origin + (*d - eps) * r.direction;
      const fcl::CollisionObjectd probe(std::make_shared<fcl::Sphered>(1e-7), pt);
      const double gap = fclDistance(probe, body);
      EXPECT_GE(gap, 0.0) << "ray " << k;
      EXPECT_LE(gap, eps + 1e-6) << "ray " << k << ": the surface is farther than the analytic hit";
    }
  }
}

TEST(MovingObstacleRays, TheObstacleIsWhereItsMotionPutsItAtTheScanTime) {
  const DynamicObstacle o = makeShape(DynamicObstacle::Shape::Sphere, Eigen::Vector3d(4.0, -3.0, 1.0),
                                      Eigen::Vector3d(0.0, 1.0, 0.0));
  const Eigen::Vector3d origin(0.0, 0.0, 1.0), ahead = Eigen::Vector3d::UnitX();
  EXPECT_FALSE(rayHitDistance(o, origin, ahead, 10.0, 0.0));   // 3 m to the side at t = 0
  const auto d = rayHitDistance(o, origin, ahead, 10.0, 3.0);  // centred on the ray at t = 3
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 4.0 - o.radius, 1e-12);
  EXPECT_FALSE(rayHitDistance(o, origin, ahead, 3.5, 3.0));               // beyond max range
  EXPECT_FALSE(rayHitDistance(o, origin, -ahead, 10.0, 3.0));             // behind the origin
  EXPECT_EQ(*rayHitDistance(o, o.centreAt(3.0), ahead, 10.0, 3.0), 0.0);  // from inside
}

TEST(MovingObstacleRays, SensorLabelsMovingReturnsAndTheNearestSurfaceWins) {
  // A sphere moving along y in front of the wall at x = 3, then one behind it.
  std::vector<DynamicObstacle> obstacles{
      makeShape(DynamicObstacle::Shape::Sphere, Eigen::Vector3d(2.0, -1.0, 1.0),
                Eigen::Vector3d(0.0, 1.0, 0.0)),
      makeShape(DynamicObstacle::Shape::Box, Eigen::Vector3d(4.5, 0.0, 1.0), Eigen::Vector3d::Zero())};
  const auto rays = std::make_shared<const MovingObstacleRays>(obstacles);
  RangeSensor sensor(test::cameraConfig(), test::wallTree(), 1);
  sensor.addLabelledIntersector(MovingObstacleRays::intersector(rays));
  const Eigen::Vector3d origin(0.0, 0.0, 1.0);
  const RangeScan scan = sensor.scan(origin, Eigen::Quaterniond::Identity(), 1.0);
  ASSERT_FALSE(scan.movingHits.empty());
  const Eigen::Vector3d c = obstacles[0].centreAt(1.0);
  for (const auto& r : scan.movingHits) {
    EXPECT_EQ(r.obstacle, 0);  // the box is hidden behind the wall
    EXPECT_NEAR((r.point - c).norm(), obstacles[0].radius, 1e-9);
  }
  for (const auto& h : scan.hits) EXPECT_NEAR(h.x(), test::kWallFaceX, 1e-4);  // wall returns stay static
  // Without the sphere the same rays hit the wall: every ray still returns exactly once.
  RangeSensor plain(test::cameraConfig(), test::wallTree(), 1);
  const RangeScan bare = plain.scan(origin, Eigen::Quaterniond::Identity(), 1.0);
  EXPECT_EQ(scan.hits.size() + scan.movingHits.size() + scan.freeEnds.size(),
            bare.hits.size() + bare.freeEnds.size());
}

}  // namespace
}  // namespace morphplan
