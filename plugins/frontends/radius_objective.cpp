#include "plugins/frontends/radius_objective.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>

#include "state_spaces/position_radius_state_space.h"

namespace morphplan {

namespace ob = ompl::base;

RadiusRegularisedObjective::RadiusRegularisedObjective(const ob::SpaceInformationPtr& si, double radiusWeight,
                                                       double maxRadius)
    : ob::OptimizationObjective(si), radiusWeight_(radiusWeight), maxRadius_(maxRadius) {
  description_ = "Path length + radius regularisation";
  // Admissible cost-to-go: the position distance to a goal state (the radius term is >= 0).
  setCostToGoHeuristic([](const ob::State* s, const ob::Goal* goal) {
    const auto* g = dynamic_cast<const ob::GoalState*>(goal);
    if (!g) return ob::Cost(0.0);
    const auto* a = s->as<PositionRadiusStateSpace::StateType>();
    const auto* b = g->getState()->as<PositionRadiusStateSpace::StateType>();
    return ob::Cost((a->getPosition() - b->getPosition()).norm());
  });
}

ob::Cost RadiusRegularisedObjective::stateCost(const ob::State*) const {
  return identityCost();
}

double RadiusRegularisedObjective::segmentCost(double length, double r0, double r1, double radiusWeight,
                                               double maxRadius) {
  const double e0 = (r0 - maxRadius) / maxRadius, e1 = (r1 - maxRadius) / maxRadius;
  return length * (1.0 + radiusWeight * (e0 * e0 + e0 * e1 + e1 * e1) / 3.0);
}

ob::Cost RadiusRegularisedObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const auto* a = s1->as<PositionRadiusStateSpace::StateType>();
  const auto* b = s2->as<PositionRadiusStateSpace::StateType>();
  const double length = (a->getPosition() - b->getPosition()).norm();
  return ob::Cost(segmentCost(length, a->getRadius(), b->getRadius(), radiusWeight_, maxRadius_));
}

ob::Cost RadiusRegularisedObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  const auto* a = s1->as<PositionRadiusStateSpace::StateType>();
  const auto* b = s2->as<PositionRadiusStateSpace::StateType>();
  return ob::Cost((a->getPosition() - b->getPosition()).norm());
}

}  // namespace morphplan
