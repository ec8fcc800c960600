#pragma once
// The sampled constraint penalties of paper Eq. 11-13 and the radius regulariser (SORR), each
// with its analytic gradient with respect to the flat state [sigma, sigma', sigma''] at one
// sample. The integration over time (trapezoid weights) lives in the objective.
#include <Eigen/Core>
#include <vector>

#include "collision/shape_clearance.h"
#include "core/scene.h"

namespace morphplan {

/** Penalty shape applied to a constraint violation x > 0. */
enum class PenaltyKind {
  /** x^3: smooth, gentle near zero. */
  Cubic,
  /** C^2 smoothed |x| with transition width epsilon: cubic below epsilon, linear above. */
  SmoothedL1,
};

/** phi(x) and phi'(x) (both zero for x <= 0). Inline: it runs ~10 times per sample, almost
 *  always on an inactive constraint (x <= 0). */
inline void penaltyFunction(PenaltyKind kind, double epsilon, double x, double& value, double& slope) {
  if (x <= 0.0) {
    value = 0.0;
    slope = 0.0;
    return;
  }
  if (kind == PenaltyKind::Cubic) {
    value = x * x * x;
    slope = 3.0 * x * x;
    return;
  }
  if (x < epsilon) {
    const double e3 = epsilon * epsilon * epsilon;
    value = (epsilon - 0.5 * x) * x * x * x / e3;
    slope = (3.0 * epsilon - 2.0 * x) * x * x / e3;
  } else {
    value = x - 0.5 * epsilon;
    slope = 1.0;
  }
}

/** Weights of every term (already including any retry scale). */
struct PenaltyWeights {
  double velocity = 1e4;
  double acceleration = 1e4;
  double radiusRate = 1e4;
  double radiusAcc = 1e4;
  double radiusRange = 1e5;
  double safety = 1e5;
  double bounds = 1e4;
  /** a in a ((r - r_max) / r_max)^2 (a cost term, not a penalty). */
  double sorr = 3.0;
};

/** The flat state at one sample and the gradient of a cost with respect to it. */
struct FlatState {
  /** sigma, sigma', sigma'' (columns x, y, z, r). */
  Eigen::Vector4d pos, vel, acc;
};

/** The last centre query of one sample point, kept across evaluations for exact culling: the
 *  interpolated field changes by at most |dx|_1 (one per metre along each axis, between the
 *  outermost voxel centres; collision/shape_clearance.h), so a sample that moved by dp keeps
 *  D(p) >= centre - |dp|_1 and, while that bound keeps the bounding sphere outside the margin,
 *  its safety term is exactly zero without a field query. */
struct SafetyCullCache {
  /** The same for one body point: its last queried position and distance. */
  struct Point {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double distance = 0.0;
    bool valid = false;
  };
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double centre = 0.0;
  /** Per body point (sized on first use): a point whose bound keeps it outside the margin has
   *  no violation, so it is skipped without a query (it would add nothing). */
  std::vector<Point> points;
  /** Whether p was queried inside the interpolated grid (outside it bounds nothing nearby). */
  bool valid = false;
  /** Field queries (centre and body points) this cache has saved. */
  long culled = 0;
};

/** Which terms a sample contributed (for the breakdown in benchmarks and debugging). */
struct PenaltyBreakdown {
  double dynamics = 0.0, radius = 0.0, sorr = 0.0, safety = 0.0, bounds = 0.0;
  /** Samples where the body points had to be queried (centre query inconclusive). */
  long bodyQueries = 0;
  double total() const { return dynamics + radius + sorr + safety + bounds; }
};

/** Evaluates the sample integrand P(sigma, sigma', sigma''). */
class SamplePenalty {
 public:
  PenaltyKind kind = PenaltyKind::SmoothedL1;
  /** Smoothing width of the radius-range and bounds terms (violations in m) and of the radius
   *  rate and acceleration terms. */
  double epsilon = 1e-2;
  /** Smoothing width of the full-shape safety term (violation margin - D, m). */
  double epsilonSafety = 1e-2;
  /** Smoothing width of the speed and acceleration terms (violations of v^2, a^2). */
  double epsilonDynamics = 1e-2;
  PenaltyWeights weights;
  double maxVel = 2.0, maxAcc = 3.0, maxRadiusRate = 0.3, maxRadiusAcc = 1.0;
  /** Radius bounds for the range penalty; the SORR reference r_max of the robot. */
  double rMin = 0.131, rMax = 0.211, sorrReference = 0.211;
  /** Whether SORR is part of the sampled integrand (false: the objective integrates it exactly). */
  bool sampledSorr = false;
  /** Whether the radius is a variable (adaptive): enables radius rate/acc/range terms. */
  bool radiusFree = true;
  /** D_margin, m. */
  double margin = 0.05;
  /** Constant yaw for the attitude R(a), rad. */
  double yaw = 0.0;
  /** Full-shape clearance (null disables the safety term). */
  const ShapeClearance* clearance = nullptr;
  /** Region the body must stay in, shrunk by boundsMargin (disabled when boundsMargin < 0). */
  Bounds bounds;
  double boundsMargin = -1.0;

  /** Returns P and adds dP/d(state) to `grad`; accumulates the breakdown when given. When
   *  `active` is given it is set to whether any term contributed a value or a gradient (false
   *  means P = 0 and nothing was added to `grad`). `cull` (optional) is this sample's
   *  SafetyCullCache: read to skip the centre query when it proves the term zero, updated
   *  after a query; value and gradient are the same with or without it. */
  double evaluate(const FlatState& s, FlatState& grad, PenaltyBreakdown* breakdown = nullptr,
                  bool* active = nullptr, SafetyCullCache* cull = nullptr) const;

  /** Only the radius-range term at radius r (zero unless radiusFree); its slope d/dr. */
  double radiusRangeTerm(double r, double& slope) const {
    slope = 0.0;
    if (!radiusFree) return 0.0;
    double up = 0.0, down = 0.0;
    const double value =
        bound(r - rMax, weights.radiusRange, up) + bound(rMin - r, weights.radiusRange, down);
    slope = up - down;
    return value;
  }

  /** Only the full-shape safety term (exposed for tests and benchmarks). */
  double safetyTerm(const Eigen::Vector3d& p, double r, const Eigen::Vector3d& a, Eigen::Vector3d& dP,
                    double& dR, Eigen::Vector3d& dA, bool* queriedBody = nullptr,
                    SafetyCullCache* cull = nullptr) const;

 private:
  double bound(double x, double weight, double& slope) const { return bound(x, weight, slope, epsilon); }
  double bound(double x, double weight, double& slope, double eps) const {
    if (x <= 0.0) {
      slope = 0.0;
      return 0.0;
    }
    double value = 0.0;
    penaltyFunction(kind, eps, x, value, slope);
    slope *= weight;
    return weight * value;
  }
};

}  // namespace morphplan
