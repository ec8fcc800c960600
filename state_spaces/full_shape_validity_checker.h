#pragma once
// OMPL validity of a (position, radius) state: the full body (cylinder of radius r, height h,
// plus the payload when attached) keeps the safety margin from every obstacle and stays inside
// the scene bounds.
#include <ompl/base/StateValidityChecker.h>

#include <atomic>

#include "collision/shape_clearance.h"
#include "core/scene.h"

namespace morphplan {

/** The body's extent about its origin, for the bounds test. */
struct BodyExtent {
  /** Horizontal extent of the payload about the body axis, m (0 without payload). */
  double payloadHorizontal = 0.0;
  /** Lowest and highest body point relative to the origin, m. */
  double zLow = -0.05, zHigh = 0.05;
  /** Horizontal extent at radius r. */
  double horizontal(double r) const { return std::max(r, payloadHorizontal); }
  /** Computes the extent of a sampled shape. */
  static BodyExtent of(const ShapeClearance& clearance);
  /** True when the body at (p, r) lies inside `bounds`. */
  bool inside(const Bounds& bounds, const Eigen::Vector3d& p, double r) const {
    return slack(bounds, p, r) >= 0.0;
  }
  /** Distance the body at (p, r) may move before leaving `bounds` (negative when outside), m. */
  double slack(const Bounds& bounds, const Eigen::Vector3d& p, double r) const;
};

/** State validity from the full-shape clearance on the distance field. */
class FullShapeValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /** @param si space information (its space must be a PositionRadiusStateSpace);
   *  @param clearance full-shape clearance; @param bounds region the body must stay in;
   *  @param margin D_margin, m. */
  FullShapeValidityChecker(const ompl::base::SpaceInformationPtr& si, ShapeClearancePtr clearance,
                           const Bounds& bounds, double margin);
  /** Valid: inside the bounds, radius within the space's bounds, clearance >= margin. */
  bool isValid(const ompl::base::State* state) const override;
  /** Validity plus the clearance above the margin (clearance - margin), m. */
  bool isValid(const ompl::base::State* state, double& dist) const override;
  /** clearance - margin, m (negative when invalid). */
  double clearance(const ompl::base::State* state) const override;
  /** Number of clearance evaluations so far (states and motion sweeps). */
  std::size_t evaluations() const { return evaluations_.load(); }
  /** Adds clearance evaluations made elsewhere (the motion validator's sweeps). */
  void countEvaluations(std::size_t n) const { evaluations_ += n; }
  /** The full-shape clearance used. */
  const ShapeClearance& shapeClearance() const { return *clearance_; }
  /** D_margin. */
  double margin() const { return margin_; }
  /** True when (p, r) lies in the bounds (body included) and the radius range. */
  bool inBounds(const Eigen::Vector3d& p, double r) const;
  /** BodyExtent::slack of the bounds, or -1 outside the radius range. */
  double boundsSlack(const Eigen::Vector3d& p, double r) const;

 private:
  ShapeClearancePtr clearance_;
  Bounds bounds_;
  double margin_;
  BodyExtent extent_;
  double rLo_, rHi_;
  mutable std::atomic<std::size_t> evaluations_{0};
};

}  // namespace morphplan
