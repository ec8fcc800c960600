#pragma once
// OMPL optimisation objective for (position, radius) paths: length plus the radius
// regularisation a ((r - r_max) / r_max)^2 integrated over the path length, so sampling-based
// planners also prefer to stay large (the geometric analogue of the A* edge cost).
#include <ompl/base/OptimizationObjective.h>

namespace morphplan {

/** Cost of a straight motion: L (1 + a (e0^2 + e0 e1 + e1^2) / 3), e = (r - r_max) / r_max,
 *  exact for a radius linear along the segment. */
class RadiusRegularisedObjective : public ompl::base::OptimizationObjective {
 public:
  /** @param radiusWeight a; @param maxRadius r_max. */
  RadiusRegularisedObjective(const ompl::base::SpaceInformationPtr& si, double radiusWeight,
                             double maxRadius);
  /** Zero: the cost lives on motions. */
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /** Length plus the integrated radius term. */
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /** Position distance (admissible: the radius term is non-negative). */
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;
  /** Cost of a straight motion given its ends (for tests and the benchmark). */
  static double segmentCost(double length, double r0, double r1, double radiusWeight, double maxRadius);

 private:
  double radiusWeight_, maxRadius_;
};

}  // namespace morphplan
