#pragma once
// OMPL state space of the morphing ring: position in R^3 times the cylinder radius in
// [r_min, r_max]. The metric is the position distance plus a weighted radius distance, so a
// planner can trade a shrink against a detour.
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Core>
#include <memory>

namespace morphplan {

/** R^3 x [r_min, r_max] with the default projection onto x, y, z. */
class PositionRadiusStateSpace : public ompl::base::CompoundStateSpace {
 public:
  /** A state: position and radius. */
  class StateType : public ompl::base::CompoundStateSpace::StateType {
   public:
    /** Position, m. */
    Eigen::Vector3d getPosition() const {
      const double* v = as<ompl::base::RealVectorStateSpace::StateType>(0)->values;
      return {v[0], v[1], v[2]};
    }
    /** Cylinder radius, m. */
    double getRadius() const { return as<ompl::base::RealVectorStateSpace::StateType>(1)->values[0]; }
    /** Sets the position. */
    void setPosition(const Eigen::Vector3d& p) {
      double* v = as<ompl::base::RealVectorStateSpace::StateType>(0)->values;
      v[0] = p.x();
      v[1] = p.y();
      v[2] = p.z();
    }
    /** Sets the radius. */
    void setRadius(double r) { as<ompl::base::RealVectorStateSpace::StateType>(1)->values[0] = r; }
  };

  /** @param rMin,rMax radius bounds (equal bounds are widened by 1e-9 m so OMPL can sample);
   *  @param radiusWeight weight of |r1 - r2| in the metric (position weight 1). */
  PositionRadiusStateSpace(double rMin, double rMax, double radiusWeight = 1.0);

  /** Sets the position bounds (a box). */
  void setPositionBounds(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  /** Position bounds. */
  const ompl::base::RealVectorBounds& getPositionBounds() const;
  /** Radius bounds as given to the constructor. */
  double minRadius() const { return rMin_; }
  double maxRadius() const { return rMax_; }
  /** Weight of the radius in the metric. */
  double radiusWeight() const { return getSubspaceWeight(1); }

  /** Registers the xyz projection as the default. */
  void registerProjections() override;
  /** Allocates a state of this space's StateType. */
  ompl::base::State* allocState() const override;
  /** Frees a state allocated by allocState. */
  void freeState(ompl::base::State* state) const override;

 private:
  double rMin_, rMax_;
};

/** Shared ownership. */
using PositionRadiusStateSpacePtr = std::shared_ptr<PositionRadiusStateSpace>;

/** Projection of a PositionRadiusStateSpace state onto its position. */
class PositionProjection : public ompl::base::ProjectionEvaluator {
 public:
  /** @param space the state space projected. */
  explicit PositionProjection(const ompl::base::StateSpace* space);
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override;
  void project(const ompl::base::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override;
};

}  // namespace morphplan
