#include "plugins/optimizers/penalty_terms.h"

#include "core/flatness.h"

namespace morphplan {

double SamplePenalty::safetyTerm(const Eigen::Vector3d& p, double r, const Eigen::Vector3d& a,
                                 Eigen::Vector3d& dP, double& dR, Eigen::Vector3d& dA, bool* queriedBody,
                                 SafetyCullCache* cull) const {
  if (queriedBody) *queriedBody = false;
  if (!clearance || weights.safety <= 0.0) return 0.0;
  // One centre query decides: if the whole body's bounding sphere keeps the margin, no point
  // can violate it and the (zero) term needs no body points.
  const DistanceField& field = clearance->field();
  // Exact culling (SafetyCullCache): the bound from this sample's last query. The guard covers
  // the rounding of the bound itself.
  constexpr double kCullGuard = 1e-9;
  if (cull && cull->valid &&
      cull->centre - (p - cull->p).lpNorm<1>() - clearance->boundingRadius(r) > margin + kCullGuard) {
    ++cull->culled;
    return 0.0;
  }
  const double centre = field.distance(p);
  if (cull) {
    cull->p = p;
    cull->centre = centre;
    cull->valid = field.interpolates(p);
  }
  if (centre - clearance->boundingRadius(r) > margin) return 0.0;
  if (queriedBody) *queriedBody = true;
  const Eigen::Matrix3d R = attitudeFromAcceleration(a, yaw);
  // The sum over the body points of ShapeClearance::penaltySum, written out here so that points
  // can be skipped without a field query: the interpolated field changes by at most one per
  // metre along each axis (collision/shape_clearance.h), so a point x_j with
  // d(x_i) - margin > |x_j - x_i|_1 for the last queried point x_i inside the grid has no
  // violation and contributes nothing (value and gradient); the same test runs against the
  // queried point with the largest slack so far. Consecutive sample points are neighbours on
  // the ring, a few cm apart. Only unsaturated distances serve as references (outside the grid
  // the field is the constant saturation distance, which bounds nothing nearby). penaltySum's
  // own lower-bound test is implied by the centre test above and is not repeated. Tested
  // against penaltySum in SamplePenalty.SafetyTermPointSkipMatchesTheFullPointSum.
  const BodySamples& samples = clearance->samples();
  const std::size_t nCyl = samples.ringDirections.size();
  const double saturated = field.maxDistance();
  Eigen::Vector3d gP = Eigen::Vector3d::Zero(), grad, refX = p, bestX = p;
  Eigen::Matrix3d gRot = Eigen::Matrix3d::Zero();
  double gR = 0.0, value = 0.0, refSlack = -1.0, bestSlack = -1.0;
  SafetyCullCache::Point* known = nullptr;
  if (cull) {
    if (cull->points.size() != samples.size()) cull->points.assign(samples.size(), SafetyCullCache::Point{});
    known = cull->points.data();
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const bool onCylinder = i < nCyl;
    const Eigen::Vector3d qB = onCylinder ? samples.cylinderPoint(i, r) : samples.payloadPoints[i - nCyl];
    const Eigen::Vector3d x = p + R * qB;
    if ((refSlack > 0.0 && refSlack > (x - refX).lpNorm<1>()) ||
        (bestSlack > 0.0 && bestSlack > (x - bestX).lpNorm<1>()))
      continue;
    // The point's own bound from an earlier evaluation (SafetyCullCache::points). A skipped
    // point never becomes a reference above; both skips only drop points that add nothing, and
    // the violating points are summed in the same order, so the sum is the same bits.
    if (known && known[i].valid && known[i].distance - (x - known[i].x).lpNorm<1>() > margin + kCullGuard) {
      ++cull->culled;
      continue;
    }
    const double d = field.distance(x, grad);
    if (known) {
      known[i].x = x;
      known[i].distance = d;
      known[i].valid = field.interpolates(x);
    }
    if (d < saturated) {
      refX = x;
      refSlack = d - margin;
      if (refSlack > bestSlack) {
        bestX = x;
        bestSlack = refSlack;
      }
    }
    const double violation = margin - d;
    if (violation <= 0.0) continue;
    double f = 0.0, df = 0.0;
    penaltyFunction(kind, epsilonSafety, violation, f, df);
    value += f;
    gP -= df * grad;
    gRot -= df * grad * qB.transpose();
    if (onCylinder) gR -= df * grad.dot(R * samples.ringDirections[i]);
  }
  if (value == 0.0) return 0.0;
  const double w = weights.safety;
  dP += w * gP;
  dR += w * gR;
  dA += attitudeGradientToAcceleration(a, yaw, w * gRot);
  return w * value;
}

double SamplePenalty::evaluate(const FlatState& s, FlatState& grad, PenaltyBreakdown* breakdown, bool* active,
                               SafetyCullCache* cull) const {
  double slope = 0.0;
  // Whether any gradient was written (a slope is nonzero only where its violation is positive).
  bool any = sampledSorr;
  double dynamics = 0.0, radius = 0.0, sorr = 0.0, safety = 0.0, boundsCost = 0.0;

  const Eigen::Vector3d v = s.vel.head<3>(), a = s.acc.head<3>();
  dynamics += bound(v.squaredNorm() - maxVel * maxVel, weights.velocity, slope, epsilonDynamics);
  grad.vel.head<3>() += 2.0 * slope * v;
  any = any || slope != 0.0;
  dynamics += bound(a.squaredNorm() - maxAcc * maxAcc, weights.acceleration, slope, epsilonDynamics);
  grad.acc.head<3>() += 2.0 * slope * a;
  any = any || slope != 0.0;

  const double r = s.pos(3);
  if (radiusFree) {
    const double rd = s.vel(3), rdd = s.acc(3);
    radius += bound(rd * rd - maxRadiusRate * maxRadiusRate, weights.radiusRate, slope);
    grad.vel(3) += 2.0 * slope * rd;
    any = any || slope != 0.0;
    radius += bound(rdd * rdd - maxRadiusAcc * maxRadiusAcc, weights.radiusAcc, slope);
    grad.acc(3) += 2.0 * slope * rdd;
    any = any || slope != 0.0;
    radius += bound(r - rMax, weights.radiusRange, slope);
    grad.pos(3) += slope;
    any = any || slope != 0.0;
    radius += bound(rMin - r, weights.radiusRange, slope);
    grad.pos(3) -= slope;
    any = any || slope != 0.0;
  }

  if (sampledSorr) {
    const double dev = (r - sorrReference) / sorrReference;
    sorr = weights.sorr * dev * dev;
    grad.pos(3) += 2.0 * weights.sorr * dev / sorrReference;
  }

  const Eigen::Vector3d p = s.pos.head<3>();
  if (boundsMargin >= 0.0) {
    for (int k = 0; k < 3; ++k) {
      boundsCost += bound(p(k) - (bounds.max(k) - boundsMargin), weights.bounds, slope);
      grad.pos(k) += slope;
      any = any || slope != 0.0;
      boundsCost += bound((bounds.min(k) + boundsMargin) - p(k), weights.bounds, slope);
      grad.pos(k) -= slope;
      any = any || slope != 0.0;
    }
  }

  Eigen::Vector3d dP = Eigen::Vector3d::Zero(), dA = Eigen::Vector3d::Zero();
  double dR = 0.0;
  bool queried = false;
  safety = safetyTerm(p, r, a, dP, dR, dA, &queried, cull);
  if (safety != 0.0) {
    grad.pos.head<3>() += dP;
    if (radiusFree) grad.pos(3) += dR;
    grad.acc.head<3>() += dA;
    any = true;
  }
  const double total = dynamics + radius + sorr + safety + boundsCost;
  if (active) *active = any || total != 0.0;

  if (breakdown) {
    breakdown->dynamics += dynamics;
    breakdown->radius += radius;
    breakdown->sorr += sorr;
    breakdown->safety += safety;
    breakdown->bounds += boundsCost;
    breakdown->bodyQueries += queried ? 1 : 0;
  }
  return total;
}

}  // namespace morphplan
