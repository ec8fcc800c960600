#include "collision/moving_obstacle_fcl.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>

namespace morphplan {

struct MovingObstacleFclChecker::Impl {
  std::vector<DynamicObstacle> obstacles;
  BodyShape shape;
  std::unique_ptr<fcl::CollisionGeometryd> payload;
  fcl::Transform3d payloadInBody = fcl::Transform3d::Identity();
  double payloadReach = 0.0;  // farthest payload point from the body origin
  double maxSpeed = 0.0;
  mutable std::size_t queries = 0;

  // The obstacle's shape grown by `d` (a fresh geometry: the sizes change with every query).
  static std::unique_ptr<fcl::CollisionGeometryd> grown(const DynamicObstacle& o, double d) {
    std::unique_ptr<fcl::CollisionGeometryd> g = grownShape(o, d);
    g->computeLocalAABB();
    return g;
  }

  static std::unique_ptr<fcl::CollisionGeometryd> grownShape(const DynamicObstacle& o, double d) {
    switch (o.shape) {
      case DynamicObstacle::Shape::Box: {
        const Eigen::Vector3d s = o.size + Eigen::Vector3d::Constant(2.0 * d);
        return std::make_unique<fcl::Boxd>(s.x(), s.y(), s.z());
      }
      case DynamicObstacle::Shape::Cylinder:
        return std::make_unique<fcl::Cylinderd>(o.radius + d, o.height + 2.0 * d);
      case DynamicObstacle::Shape::Sphere: break;
    }
    return std::make_unique<fcl::Sphered>(o.radius + d);
  }

  bool collide(const fcl::CollisionGeometryd& a, const fcl::Transform3d& ta, const fcl::CollisionGeometryd& b,
               const fcl::Transform3d& tb) const {
    ++queries;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&a, ta, &b, tb, request, result);
    return result.isCollision();
  }
};

MovingObstacleFclChecker::MovingObstacleFclChecker(std::vector<DynamicObstacle> obstacles, BodyShape shape)
    : impl_(std::make_unique<Impl>()) {
  impl_->obstacles = std::move(obstacles);
  impl_->shape = std::move(shape);
  for (const auto& o : impl_->obstacles) impl_->maxSpeed = std::max(impl_->maxSpeed, o.maxSpeed());
  if (impl_->shape.payload) {
    const Payload& pl = *impl_->shape.payload;
    if (pl.shape == Payload::Shape::Box) {
      impl_->payload = std::make_unique<fcl::Boxd>(pl.size.x(), pl.size.y(), pl.size.z());
      impl_->payloadReach = pl.offset.norm() + 0.5 * pl.size.norm();
    } else {
      impl_->payload = std::make_unique<fcl::Cylinderd>(0.5 * pl.size.x(), pl.size.z());
      impl_->payloadReach = pl.offset.norm() + std::hypot(0.5 * pl.size.x(), 0.5 * pl.size.z());
    }
    impl_->payload->computeLocalAABB();
    impl_->payloadInBody.translation() = pl.offset;
  }
}

MovingObstacleFclChecker::~MovingObstacleFclChecker() = default;

MovingObstacleFclChecker::Contact MovingObstacleFclChecker::firstContact(const BodyPose& pose, double t,
                                                                         double inflation) const {
  Contact contact;
  if (impl_->obstacles.empty()) return contact;
  if (!pose.position.allFinite() || !pose.rotation.allFinite() || !std::isfinite(pose.radius) ||
      !(pose.radius > 0.0) || !std::isfinite(t) || !std::isfinite(inflation)) {
    contact.obstacle = 0;
    return contact;
  }
  fcl::Transform3d body = fcl::Transform3d::Identity();
  body.linear() = pose.rotation;
  body.translation() = pose.position;
  fcl::Cylinderd cylinder(pose.radius, impl_->shape.height);
  cylinder.computeLocalAABB();
  const double reach = std::max(std::hypot(pose.radius, 0.5 * impl_->shape.height), impl_->payloadReach);
  const double d = std::max(inflation, 0.0);
  for (std::size_t i = 0; i < impl_->obstacles.size(); ++i) {
    const DynamicObstacle& o = impl_->obstacles[i];
    fcl::Transform3d at = fcl::Transform3d::Identity();
    at.translation() = o.centreAt(t);
    // Bounding spheres apart: no contact (the grown box's corner is at most sqrt(3) d farther).
    if ((at.translation() - pose.position).norm() > reach + o.boundingRadius() + std::sqrt(3.0) * d) continue;
    const std::unique_ptr<fcl::CollisionGeometryd> shape = Impl::grown(o, d);
    if (impl_->payload && impl_->collide(*impl_->payload, body * impl_->payloadInBody, *shape, at)) {
      contact.obstacle = static_cast<int>(i);
      contact.payload = true;
      return contact;
    }
    if (impl_->collide(cylinder, body, *shape, at)) {
      contact.obstacle = static_cast<int>(i);
      return contact;
    }
  }
  return contact;
}

double MovingObstacleFclChecker::maxObstacleSpeed() const {
  return impl_->maxSpeed;
}

const std::vector<DynamicObstacle>& MovingObstacleFclChecker::obstacles() const {
  return impl_->obstacles;
}

std::size_t MovingObstacleFclChecker::queries() const {
  return impl_->queries;
}

}  // namespace morphplan
