#pragma once
// Full-shape clearance D_S(p, r, R, payload): the smallest signed distance over the body's
// sample points placed at p + R q_B. Used by the search (pruning) and the optimizer (penalty).
//
// Early exit. Every query first reads the field at the body origin, d_c. The interpolated
// field changes by at most one per metre along each axis (its voxel values are distances
// between voxel centres, shifted by the same half voxel), so every sample point q satisfies
// D(p + R q) >= d_c - |R q|_1 >= d_c - sqrt(3) B(r), B = boundingRadius(r). With one voxel of
// slack for the transform's own approximation, lowerBound = d_c - sqrt(3) B(r) - res.
// When lowerBound > skipMargin() (default 0.5 m) the body points are not read:
//   - clearance()/evaluate() return lowerBound itself (> skipMargin, activePoint = -1) with
//     the gradient of that bound (centre gradient, -sqrt(3) dB/dr, zero attitude term);
//   - penaltySum() returns 0 with no gradient when lowerBound > margin.
// Second tier, upright body only (clearance(), evaluate() with R = I): each side ring sits at
// a level centre c_l = p + z_l, and its points lie within r |u|_1 <= r L (L = ringReach(),
// sqrt(2) for the side rings) of it in L1, payload points within |q|_1 of p; so
// levelBound = min(min_l D(c_l) - r L, D(p) - max |q|_1) bounds every sample point from three or
// four queries. Above skipMargin() it is returned like lowerBound (activePoint = -1; gradient of
// the bound at its minimising centre). Below, the exact minimum starts from those centres as
// references for skipping points (see clearance()).
// So any caller whose margin is <= skipMargin() gets exact minima, penalties and gradients
// whenever the body is within its margin of an obstacle. setSkipMargin(infinity) disables
// the early exit (benchmarks, tests).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "collision/body_shape.h"
#include "collision/distance_field.h"

namespace morphplan {

/** Clearance with its gradient with respect to position, radius and attitude. */
struct ClearanceResult {
  /** Minimum signed distance over the sample points, m. */
  double clearance = 0.0;
  /** d clearance / d p. */
  Eigen::Vector3d dPosition = Eigen::Vector3d::Zero();
  /** d clearance / d r. */
  double dRadius = 0.0;
  /** d clearance / d R (entry (i,j) = derivative by R(i,j)); zero for an upright query. */
  Eigen::Matrix3d dRotation = Eigen::Matrix3d::Zero();
  /** Index of the minimising sample point. */
  int activePoint = -1;
};

/** Evaluates the full-shape clearance on a distance field. */
class ShapeClearance {
 public:
  /** @param field the scene's distance field; @param shape cylinder height and payload;
   *  @param sampling surface sampling resolution. */
  ShapeClearance(DistanceFieldPtr field, BodyShape shape, BodySampling sampling = {});

  /** Clearance of the upright body at p with radius r. */
  double clearance(const Eigen::Vector3d& p, double r) const;
  /** Whether clearance(p, r) >= threshold, for threshold <= skipMargin() (the same answer),
   *  stopping at the first sample point below it. */
  bool clearAbove(const Eigen::Vector3d& p, double r, double threshold) const;
  /** Clearance at attitude R, with gradients. */
  ClearanceResult evaluate(const Eigen::Vector3d& p, double r, const Eigen::Matrix3d& R) const;
  /** Every sample point's signed distance minus `margin`, summed through `penalty` — lets the
   *  optimizer penalise all violating points, not only the closest. Returns the summed value and
   *  accumulates gradients (scaled by penalty'(violation)). `penalty` maps violation v>0 to
   *  (value, derivative). */
  template <class Penalty>
  double penaltySum(const Eigen::Vector3d& p, double r, const Eigen::Matrix3d& R, double margin,
                    Penalty&& penalty, Eigen::Vector3d& dP, double& dR, Eigen::Matrix3d& dRot) const;

  /** The distance field. */
  const DistanceField& field() const { return *field_; }
  /** The body geometry. */
  const BodyShape& shape() const { return shape_; }
  /** Sample points. */
  const BodySamples& samples() const { return samples_; }
  /** A radius that bounds the whole body (cylinder and payload) about the body origin at r. */
  double boundingRadius(double r) const;

  /** Lower bound on the clearance from the field at the body origin (see the file comment). */
  double lowerBound(const Eigen::Vector3d& p, double r) const;
  /** Above this lower bound the body points are skipped (see the file comment), m. */
  double skipMargin() const { return skipMargin_; }
  /** Sets the early-exit threshold; +infinity means always evaluate every point. */
  void setSkipMargin(double margin) { skipMargin_ = margin; }
  /** The upright body's level bound (see the file comment); -infinity where a centre leaves
   *  the grid. */
  double levelBound(const Eigen::Vector3d& p, double r) const;
  /** Largest |u|_1 over the cylinder samples' radial directions (sqrt(2) for the side rings). */
  double ringReach() const { return ringReach_; }

 private:
  static constexpr double kSqrt3 = 1.7320508075688772;
  DistanceFieldPtr field_;
  BodyShape shape_;
  BodySamples samples_;
  double payloadBoundingRadius_ = 0.0;
  double skipMargin_ = 0.5;
  /** Distinct axial offsets of the cylinder samples (the ring levels). */
  std::vector<Eigen::Vector3d> levels_;
  double ringReach_ = 0.0, payloadReach_ = 0.0;
  /** Level bound with the centre that attains it (for its gradient) and d bound / d r. */
  struct LevelBound {
    double value = -std::numeric_limits<double>::infinity();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double dRadius = 0.0;
  };
  LevelBound levelBoundAt(const Eigen::Vector3d& p, double r) const;
  /** Minimum over the upright body's sample points, exact unless it falls below stopBelow
   *  (then some value below stopBelow). */
  double sampledMinimum(const Eigen::Vector3d& p, double r, double stopBelow) const;
};

/** Shared ownership. */
using ShapeClearancePtr = std::shared_ptr<const ShapeClearance>;

template <class Penalty>
double ShapeClearance::penaltySum(const Eigen::Vector3d& p, double r, const Eigen::Matrix3d& R, double margin,
                                  Penalty&& penalty, Eigen::Vector3d& dP, double& dR,
                                  Eigen::Matrix3d& dRot) const {
  if (lowerBound(p, r) > margin) return 0.0;
  double total = 0.0;
  Eigen::Vector3d grad;
  const std::size_t nCyl = samples_.ringDirections.size();
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const bool onCylinder = i < nCyl;
    const Eigen::Vector3d qB = onCylinder ? samples_.cylinderPoint(i, r) : samples_.payloadPoints[i - nCyl];
    const double d = field_->distance(p + R * qB, grad);
    const double violation = margin - d;
    if (violation <= 0.0) continue;
    double value = 0.0, slope = 0.0;
    penalty(violation, value, slope);
    total += value;
    // d violation / d x = -grad(D) . d(p + R q)/dx
    dP -= slope * grad;
    dRot -= slope * grad * qB.transpose();
    if (onCylinder) dR -= slope * grad.dot(R * samples_.ringDirections[i]);
  }
  return total;
}

inline double ShapeClearance::boundingRadius(double r) const {
  const double h = 0.5 * shape_.height;
  return std::max(std::sqrt(r * r + h * h), payloadBoundingRadius_);
}

inline double ShapeClearance::lowerBound(const Eigen::Vector3d& p, double r) const {
  // Outside the grid the field is a constant maxDistance, which bounds nothing nearby.
  if (!field_->interpolates(p)) return -std::numeric_limits<double>::infinity();
  return field_->distance(p) - kSqrt3 * boundingRadius(r) - field_->resolution();
}

}  // namespace morphplan
