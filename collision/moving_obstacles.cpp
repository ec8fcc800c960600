#include "collision/moving_obstacles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace morphplan {

namespace {

/** A vertical axis-aligned prism: rounded-rectangle cross-section (half extents ex, ey,
 *  rounding radius rho) times [-hz, hz] about `centre`. */
struct Prism {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double ex = 0.0, ey = 0.0, rho = 0.0, hz = 0.0;
  /** d rho / d r: 1 for the ring cylinder, 0 for the payload. */
  double rhoByR = 0.0;
};

double signOf(double x) {
  return x < 0.0 ? -1.0 : 1.0;
}

/** Signed distance of the point d to prism q (centred at the origin), with its gradient by d
 *  and by rho. */
double prismDistance(const Eigen::Vector3d& d, const Prism& q, Eigen::Vector3d& gradD, double& gradRho) {
  const double qx = std::abs(d.x()) - q.ex, qy = std::abs(d.y()) - q.ey;
  double a = 0.0;
  Eigen::Vector2d ga;
  if (qx > 0.0 || qy > 0.0) {
    const double mx = std::max(qx, 0.0), my = std::max(qy, 0.0);
    a = std::hypot(mx, my);
    ga << mx / a * signOf(d.x()), my / a * signOf(d.y());
  } else if (qx >= qy) {
    a = qx;
    ga << signOf(d.x()), 0.0;
  } else {
    a = qy;
    ga << 0.0, signOf(d.y());
  }
  a -= q.rho;
  const double b = std::abs(d.z()) - q.hz;
  const double gb = signOf(d.z());
  double wa = 0.0, wb = 0.0, value = 0.0;
  if (a > 0.0 && b > 0.0) {
    value = std::hypot(a, b);
    wa = a / value;
    wb = b / value;
  } else if (a >= b) {
    value = a;
    wa = 1.0;
  } else {
    value = b;
    wb = 1.0;
  }
  gradD << wa * ga.x(), wa * ga.y(), wb * gb;
  gradRho = -wa;
  return value;
}

}  // namespace

MovingObstacleSet::MovingObstacleSet(std::vector<DynamicObstacle> obstacles, BodyShape shape)
    : obstacles_(std::move(obstacles)), shape_(std::move(shape)) {
  for (const DynamicObstacle& o : obstacles_) {
    maxSpeeds_.push_back(o.maxSpeed());
    switch (o.shape) {
      case DynamicObstacle::Shape::Box:
        obstacleReachXY_.push_back(0.5 * std::hypot(o.size.x(), o.size.y()));
        obstacleReachZ_.push_back(0.5 * o.size.z());
        break;
      case DynamicObstacle::Shape::Cylinder:
        obstacleReachXY_.push_back(o.radius);
        obstacleReachZ_.push_back(0.5 * o.height);
        break;
      case DynamicObstacle::Shape::Sphere:
        obstacleReachXY_.push_back(o.radius);
        obstacleReachZ_.push_back(o.radius);
        break;
    }
  }
  bodyReachZ_ = 0.5 * shape_.height;
  if (shape_.payload) {
    const Payload& pl = *shape_.payload;
    const double xy =
        pl.shape == Payload::Shape::Box ? 0.5 * std::hypot(pl.size.x(), pl.size.y()) : 0.5 * pl.size.x();
    bodyReachXY_ = std::hypot(pl.offset.x(), pl.offset.y()) + xy;
    bodyReachZ_ = std::max(bodyReachZ_, std::abs(pl.offset.z()) + 0.5 * pl.size.z());
  }
}

double MovingObstacleSet::distanceTo(std::size_t k, const Eigen::Vector3d& c, const Eigen::Vector3d& p,
                                     double r, Eigen::Vector3d& gradD, double& gradR) const {
  const DynamicObstacle& o = obstacles_[k];
  Prism parts[2];
  int nParts = 1;
  parts[0].centre = p;
  parts[0].rho = r;
  parts[0].hz = 0.5 * shape_.height;
  parts[0].rhoByR = 1.0;
  if (shape_.payload) {
    const Payload& pl = *shape_.payload;
    Prism& q = parts[nParts++];
    q.centre = p + pl.offset;
    q.hz = 0.5 * pl.size.z();
    if (pl.shape == Payload::Shape::Box) {
      q.ex = 0.5 * pl.size.x();
      q.ey = 0.5 * pl.size.y();
    } else {
      q.rho = 0.5 * pl.size.x();
    }
  }
  double sphere = 0.0;
  for (int i = 0; i < nParts; ++i) {
    Prism& q = parts[i];
    switch (o.shape) {
      case DynamicObstacle::Shape::Box:
        q.ex += 0.5 * o.size.x();
        q.ey += 0.5 * o.size.y();
        q.hz += 0.5 * o.size.z();
        break;
      case DynamicObstacle::Shape::Cylinder:
        q.rho += o.radius;
        q.hz += 0.5 * o.height;
        break;
      case DynamicObstacle::Shape::Sphere: sphere = o.radius; break;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nParts; ++i) {
    Eigen::Vector3d g;
    double gRho = 0.0;
    const double value = prismDistance(c - parts[i].centre, parts[i], g, gRho) - sphere;
    if (value < best) {
      best = value;
      gradD = g;
      gradR = gRho * parts[i].rhoByR;
    }
  }
  return best;
}

double MovingObstacleSet::cylinderGap(std::size_t k, const Eigen::Vector3d& c, const Eigen::Vector3d& p,
                                      double r) const {
  // Two shapes inside disjoint vertical cylinders are at least the larger of the cylinders'
  // horizontal and vertical gaps apart. The 1e-9 m keeps the cheap bound below the exact one
  // despite rounding (the callers subtract it), so comparisons with it come out as with the
  // exact term.
  const Eigen::Vector3d d = c - p;
  const double gap =
      std::max(std::sqrt(d.x() * d.x() + d.y() * d.y()) - (obstacleReachXY_[k] + std::max(r, bodyReachXY_)),
               std::abs(d.z()) - (obstacleReachZ_[k] + bodyReachZ_));
  return gap;
}

double MovingObstacleSet::clearance(const Eigen::Vector3d& p, double r, double t, Eigen::Vector3d* gradP,
                                    double* gradR, double* gradT) const {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d bestGradD = Eigen::Vector3d::Zero();
  double bestGradR = 0.0;
  std::size_t bestK = 0;
  const std::size_t n = obstacles_.size();
  // The optimizer asks this at every sample of every evaluation, and most obstacles are far
  // from most samples: the exact distance of the nearest-looking obstacle first, then only of
  // those whose cheap bound does not exceed the best so far. Ties go to the lowest index, as in
  // a plain loop, so the value and the gradients are exactly the plain minimum's.
  constexpr std::size_t kBuffered = 32;
  std::array<Eigen::Vector3d, kBuffered> centres;
  std::array<double, kBuffered> bounds{};
  const bool buffered = n <= kBuffered;
  const auto gapBound = [&](std::size_t k, const Eigen::Vector3d& c) {
    const double gap = cylinderGap(k, c, p, r);
    return gap > 0.0 ? gap - 1e-9 : -std::numeric_limits<double>::infinity();
  };
  std::size_t first = 0;
  if (buffered) {
    for (std::size_t k = 0; k < n; ++k) {
      centres[k] = obstacles_[k].centreAt(t);
      bounds[k] = gapBound(k, centres[k]);
      if (bounds[k] < bounds[first]) first = k;
    }
  }
  const auto consider = [&](std::size_t k) {
    const Eigen::Vector3d c = buffered ? centres[k] : obstacles_[k].centreAt(t);
    if ((buffered ? bounds[k] : gapBound(k, c)) > best) return;
    Eigen::Vector3d gD;
    double gR = 0.0;
    const double value = distanceTo(k, c, p, r, gD, gR);
    if (value < best || (value == best && k < bestK)) {
      best = value;
      bestGradD = gD;
      bestGradR = gR;
      bestK = k;
    }
  };
  if (n > 0) consider(first);
  for (std::size_t k = 0; k < n; ++k)
    if (!buffered || k != first) consider(k);
  const bool any = n > 0;
  // d = c(t) - p - offset: d/dp = -I, d/dt = c'(t).
  if (gradP) *gradP = any ? Eigen::Vector3d(-bestGradD) : Eigen::Vector3d::Zero();
  if (gradR) *gradR = any ? bestGradR : 0.0;
  if (gradT) *gradT = any ? bestGradD.dot(obstacles_[bestK].velocityAt(t)) : 0.0;
  return best;
}

double MovingObstacleSet::clearanceLowerBound(const Eigen::Vector3d& p, double r, double t0,
                                              double t1) const {
  const double mid = 0.5 * (t0 + t1), half = 0.5 * std::abs(t1 - t0);
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d gD;
  double gR = 0.0;
  for (std::size_t k = 0; k < obstacles_.size(); ++k)
    best = std::min(best, distanceTo(k, obstacles_[k].centreAt(mid), p, r, gD, gR) - maxSpeeds_[k] * half);
  return best;
}

double MovingObstacleSet::obstacleLowerBound(std::size_t k, const Eigen::Vector3d& p, double r, double t0,
                                             double t1, double cutoff) const {
  const double mid = 0.5 * (t0 + t1), half = 0.5 * std::abs(t1 - t0);
  const Eigen::Vector3d c = obstacles_[k].centreAt(mid);
  const double gap = cylinderGap(k, c, p, r);
  const double cheap = gap - maxSpeeds_[k] * half - 1e-9;
  if (gap > 0.0 && cheap >= cutoff) return cheap;
  Eigen::Vector3d gD;
  double gR = 0.0;
  return distanceTo(k, c, p, r, gD, gR) - maxSpeeds_[k] * half;
}

double MovingObstacleSet::obstacleClearance(std::size_t k, const Eigen::Vector3d& p, double r,
                                            double t) const {
  Eigen::Vector3d gD;
  double gR = 0.0;
  return distanceTo(k, obstacles_[k].centreAt(t), p, r, gD, gR);
}

}  // namespace morphplan
