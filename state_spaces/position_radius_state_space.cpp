#include "state_spaces/position_radius_state_space.h"

#include <algorithm>

#include "core/errors.h"

namespace morphplan {

namespace ob = ompl::base;

PositionRadiusStateSpace::PositionRadiusStateSpace(double rMin, double rMax, double radiusWeight)
    : rMin_(rMin), rMax_(rMax) {
  if (!(rMin > 0.0) || !(rMax >= rMin))
    throw InputError("PositionRadiusStateSpace", "need 0 < r_min <= r_max");
  if (!(radiusWeight > 0.0)) throw InputError("PositionRadiusStateSpace", "radius weight must be positive");
  setName("PositionRadius" + getName());
  type_ = ob::STATE_SPACE_TYPE_COUNT + 17;
  auto position = std::make_shared<ob::RealVectorStateSpace>(3);
  auto radius = std::make_shared<ob::RealVectorStateSpace>(1);
  ob::RealVectorBounds rb(1);
  rb.setLow(rMin);
  // OMPL samples uniformly in [low, high]; a degenerate interval is widened by a negligible amount.
  rb.setHigh(std::max(rMax, rMin + 1e-9));
  radius->setBounds(rb);
  ob::RealVectorBounds pb(3);
  pb.setLow(-1.0);
  pb.setHigh(1.0);
  position->setBounds(pb);
  addSubspace(position, 1.0);
  addSubspace(radius, radiusWeight);
  lock();
}

void PositionRadiusStateSpace::setPositionBounds(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  ob::RealVectorBounds pb(3);
  for (int i = 0; i < 3; ++i) {
    pb.setLow(i, lo[i]);
    pb.setHigh(i, hi[i]);
  }
  as<ob::RealVectorStateSpace>(0)->setBounds(pb);
}

const ob::RealVectorBounds& PositionRadiusStateSpace::getPositionBounds() const {
  return as<ob::RealVectorStateSpace>(0)->getBounds();
}

void PositionRadiusStateSpace::registerProjections() {
  registerDefaultProjection(std::make_shared<PositionProjection>(this));
}

ob::State* PositionRadiusStateSpace::allocState() const {
  auto* state = new StateType();
  allocStateComponents(state);
  return state;
}

void PositionRadiusStateSpace::freeState(ob::State* state) const {
  CompoundStateSpace::freeState(state);
}

PositionProjection::PositionProjection(const ob::StateSpace* space) : ob::ProjectionEvaluator(space) {}

void PositionProjection::defaultCellSizes() {
  const auto& b = space_->as<PositionRadiusStateSpace>()->getPositionBounds();
  cellSizes_.resize(3);
  for (int i = 0; i < 3; ++i) cellSizes_[i] = std::max(1e-3, (b.high[i] - b.low[i]) / 20.0);
}

void PositionProjection::project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const {
  const auto* s = state->as<PositionRadiusStateSpace::StateType>();
  projection = s->getPosition();
}

}  // namespace morphplan
