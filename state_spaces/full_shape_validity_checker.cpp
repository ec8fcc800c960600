#include "state_spaces/full_shape_validity_checker.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>

#include "state_spaces/position_radius_state_space.h"

namespace morphplan {

namespace ob = ompl::base;

BodyExtent BodyExtent::of(const ShapeClearance& clearance) {
  BodyExtent e;
  const BodySamples& s = clearance.samples();
  const double h = clearance.shape().height;
  e.zLow = -0.5 * h;
  e.zHigh = 0.5 * h;
  for (const auto& a : s.axialOffsets) {
    e.zLow = std::min(e.zLow, a.z());
    e.zHigh = std::max(e.zHigh, a.z());
  }
  for (const auto& q : s.payloadPoints) {
    e.zLow = std::min(e.zLow, q.z());
    e.zHigh = std::max(e.zHigh, q.z());
    e.payloadHorizontal = std::max(e.payloadHorizontal, q.head<2>().norm());
  }
  return e;
}

double BodyExtent::slack(const Bounds& b, const Eigen::Vector3d& p, double r) const {
  const double hz = horizontal(r);
  return std::min({p.x() - hz - b.min.x(), b.max.x() - p.x() - hz, p.y() - hz - b.min.y(),
                   b.max.y() - p.y() - hz, p.z() + zLow - b.min.z(), b.max.z() - p.z() - zHigh});
}

FullShapeValidityChecker::FullShapeValidityChecker(const ob::SpaceInformationPtr& si,
                                                   ShapeClearancePtr clearance, const Bounds& bounds,
                                                   double margin)
    : ob::StateValidityChecker(si), clearance_(std::move(clearance)), bounds_(bounds), margin_(margin) {
  extent_ = BodyExtent::of(*clearance_);
  const auto* space = si->getStateSpace()->as<PositionRadiusStateSpace>();
  rLo_ = space->minRadius();
  rHi_ = space->maxRadius();
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
}

bool FullShapeValidityChecker::inBounds(const Eigen::Vector3d& p, double r) const {
  return r >= rLo_ - 1e-9 && r <= rHi_ + 1e-9 && extent_.inside(bounds_, p, r);
}

double FullShapeValidityChecker::boundsSlack(const Eigen::Vector3d& p, double r) const {
  if (r < rLo_ - 1e-9 || r > rHi_ + 1e-9) return -1.0;
  return extent_.slack(bounds_, p, r);
}

bool FullShapeValidityChecker::isValid(const ob::State* state) const {
  double dist = 0.0;
  return isValid(state, dist);
}

bool FullShapeValidityChecker::isValid(const ob::State* state, double& dist) const {
  dist = clearance(state);
  const auto* s = state->as<PositionRadiusStateSpace::StateType>();
  return dist >= 0.0 && inBounds(s->getPosition(), s->getRadius());
}

double FullShapeValidityChecker::clearance(const ob::State* state) const {
  ++evaluations_;
  const auto* s = state->as<PositionRadiusStateSpace::StateType>();
  return clearance_->clearance(s->getPosition(), s->getRadius()) - margin_;
}

}  // namespace morphplan
