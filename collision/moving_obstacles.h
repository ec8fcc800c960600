#pragma once
// Time-indexed clearance of the body against the scene's moving obstacles (issue 17): the
// upright body (the ring cylinder of radius r and height h, and the payload when present, as in
// ShapeClearance and FclCollisionChecker) against each obstacle's box, cylinder or sphere at
// time t, analytically.
//
// Every body part and every obstacle prism is vertical and axis-aligned, so the Minkowski
// difference of two prisms is again a prism: its cross-section is a rounded rectangle (half
// extents add, rounding radii add: a disc is a rectangle of zero extent rounded by its radius)
// and its half-height is the sum of the two. The signed distance of the two shapes is the
// signed distance of the centre offset d = c_obstacle - c_part to that prism: with a the 2-D
// distance to the cross-section and b = |d_z| - H, sqrt(a^2 + b^2) when both are positive and
// max(a, b) otherwise (then it is minus the penetration depth). A sphere is the point prism
// offset by its radius: the part's own prism distance minus the sphere radius.
//
// Time enters only through the obstacle centre c(t), and the distance is 1-Lipschitz in d, so
// over [t0, t1] it moves by at most maxSpeed (t1 - t0) / 2 from its value at the mid time.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "collision/body_shape.h"
#include "core/dynamic_obstacle.h"

namespace morphplan {

/** The moving obstacles of a scene with the body they are checked against. */
class MovingObstacleSet {
 public:
  /** @param obstacles the scene's moving obstacles (validated); @param shape the body (cylinder
   *  height, optional payload). */
  MovingObstacleSet(std::vector<DynamicObstacle> obstacles, BodyShape shape);

  /** True when there are no obstacles. */
  bool empty() const { return obstacles_.empty(); }

  /** Full-shape clearance of the upright body at position p, radius r, scene time t against the
   *  moving shapes only (the static map is the DistanceField's), with the gradients of the
   *  closest pair (any of the pointers may be null); signed, m. +infinity without obstacles. */
  double clearance(const Eigen::Vector3d& p, double r, double t, Eigen::Vector3d* gradP = nullptr,
                   double* gradR = nullptr, double* gradT = nullptr) const;

  /** Lower bound of the clearance of the body held at (p, r) over t in [t0, t1] (for the A*'s
   *  primitive checks), m: the mid-time distance of each obstacle minus its maxSpeed times the
   *  half interval. */
  double clearanceLowerBound(const Eigen::Vector3d& p, double r, double t0, double t1) const;

  /** Number of obstacles. */
  std::size_t size() const { return obstacles_.size(); }
  /** Obstacle k's term of clearanceLowerBound (its distance at the mid time minus its maxSpeed
   *  times the half interval), or, when a cheaper bound of it (the vertical bounding cylinders
   *  of body and obstacle) already reaches `cutoff`, that smaller bound. So the result reaches
   *  `cutoff` exactly when the term does, and below `cutoff` it is the term itself. */
  double obstacleLowerBound(std::size_t k, const Eigen::Vector3d& p, double r, double t0, double t1,
                            double cutoff) const;
  /** Clearance of the body to obstacle k alone at time t, m (as clearance() for one obstacle). */
  double obstacleClearance(std::size_t k, const Eigen::Vector3d& p, double r, double t) const;

  /** The obstacles. */
  const std::vector<DynamicObstacle>& obstacles() const { return obstacles_; }
  /** The body. */
  const BodyShape& shape() const { return shape_; }

 private:
  /** Distance of the body to obstacle k with its centre at c, with the gradient by the offset
   *  d = c - body part centre and by r. */
  double distanceTo(std::size_t k, const Eigen::Vector3d& c, const Eigen::Vector3d& p, double r,
                    Eigen::Vector3d& gradD, double& gradR) const;
  /** The larger of the horizontal and vertical gaps between the vertical bounding cylinders of
   *  body and obstacle k (centre c), m: when positive, distanceTo(k, c, p, r) is at least this
   *  (less rounding). */
  double cylinderGap(std::size_t k, const Eigen::Vector3d& c, const Eigen::Vector3d& p, double r) const;

  std::vector<DynamicObstacle> obstacles_;
  std::vector<double> maxSpeeds_;
  /** Per obstacle: the horizontal radius and vertical half-extent of a vertical cylinder about
   *  its centre that contains it, m. */
  std::vector<double> obstacleReachXY_, obstacleReachZ_;
  /** The same for the body about p (ring at r = 0, so the ring adds r; payload included). */
  double bodyReachXY_ = 0.0, bodyReachZ_ = 0.0;
  BodyShape shape_;
};

/** Shared ownership. */
using MovingObstacleSetPtr = std::shared_ptr<const MovingObstacleSet>;

}  // namespace morphplan
