// Full-shape clearance over the sampled body points, with the early exit described in the header.
#include "collision/shape_clearance.h"

#include <cmath>
#include <limits>
#include <utility>

#include "core/errors.h"

namespace morphplan {

ShapeClearance::ShapeClearance(DistanceFieldPtr field, BodyShape shape, BodySampling sampling)
    : field_(std::move(field)), shape_(std::move(shape)) {
  if (!field_) throw InputError("shape clearance", "no distance field");
  samples_ = shape_.sample(sampling);
  for (const auto& q : samples_.payloadPoints)
    payloadBoundingRadius_ = std::max(payloadBoundingRadius_, q.norm());
  if (shape_.payload && shape_.payload->shape == Payload::Shape::Cylinder) {
    // The samples lie on the surface; bound the solid too, as the doc promises.
    const Payload& pl = *shape_.payload;
    const double radial = pl.offset.head<2>().norm() + 0.5 * pl.size.x();
    const double axial = std::abs(pl.offset.z()) + 0.5 * pl.size.z();
    payloadBoundingRadius_ = std::max(payloadBoundingRadius_, std::hypot(radial, axial));
  }
  for (std::size_t i = 0; i < samples_.ringDirections.size(); ++i) {
    ringReach_ = std::max(ringReach_, samples_.ringDirections[i].lpNorm<1>());
    const Eigen::Vector3d& z = samples_.axialOffsets[i];
    if (std::none_of(levels_.begin(), levels_.end(), [&](const Eigen::Vector3d& l) { return l == z; }))
      levels_.push_back(z);
  }
  for (const auto& q : samples_.payloadPoints) payloadReach_ = std::max(payloadReach_, q.lpNorm<1>());
}

ShapeClearance::LevelBound ShapeClearance::levelBoundAt(const Eigen::Vector3d& p, double r) const {
  LevelBound out;
  double value = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& z : levels_) {
    const Eigen::Vector3d c = p + z;
    if (!field_->interpolates(c)) return out;
    const double b = field_->distance(c) - r * ringReach_;
    if (b < value) {
      value = b;
      out.centre = c;
      out.dRadius = -ringReach_;
    }
  }
  if (!samples_.payloadPoints.empty()) {
    if (!field_->interpolates(p)) return out;
    const double b = field_->distance(p) - payloadReach_;
    if (b < value) {
      value = b;
      out.centre = p;
      out.dRadius = 0.0;
    }
  }
  out.value = value;
  return out;
}

double ShapeClearance::levelBound(const Eigen::Vector3d& p, double r) const {
  return levelBoundAt(p, r).value;
}

double ShapeClearance::clearance(const Eigen::Vector3d& p, double r) const {
  const double bound = lowerBound(p, r);
  if (bound > skipMargin_) return bound;
  const LevelBound levels = levelBoundAt(p, r);
  if (levels.value > skipMargin_) return levels.value;
  return sampledMinimum(p, r, -std::numeric_limits<double>::infinity());
}

bool ShapeClearance::clearAbove(const Eigen::Vector3d& p, double r, double threshold) const {
  // Both bounds hold for every sample point (file comment), so one at or above the threshold
  // decides "clear" as the exact minimum would; in the exact loop the first point below it
  // decides "not clear". The same answer as clearance(p, r) >= threshold for any threshold at
  // or below skipMargin(), with fewer field queries.
  if (lowerBound(p, r) >= threshold) return true;
  if (levelBoundAt(p, r).value >= threshold) return true;
  return sampledMinimum(p, r, threshold) >= threshold;
}

double ShapeClearance::sampledMinimum(const Eigen::Vector3d& p, double r, double stopBelow) const {
  // The interpolated field changes by at most the L1 distance between two points (each axis's
  // slope is a blend of neighbouring voxel differences, at most one voxel per voxel), so a point
  // within (d_ref - best) in L1 of a queried point at d_ref cannot lower the minimum: skipping it
  // leaves the value exact. Saturated values are not references (outside the grid the field
  // jumps to the saturation distance).
  const double saturated = field_->maxDistance();
  double best = std::numeric_limits<double>::infinity();
  // Two references: the last point queried (the next one on its ring is close) and the clearest.
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  Eigen::Vector3d last = p, top = p;
  double lastD = kNone, topD = kNone;
  auto visit = [&](const Eigen::Vector3d& w) {
    if (lastD - best > (w - last).lpNorm<1>() || topD - best > (w - top).lpNorm<1>()) return;
    const double d = field_->distance(w);
    best = std::min(best, d);
    if (d < saturated) {
      last = w;
      lastD = d;
      if (d > topD) {
        top = w;
        topD = d;
      }
    }
  };
  const std::size_t nCyl = samples_.ringDirections.size();
  for (std::size_t i = 0; i < nCyl && !(best < stopBelow); ++i)
    visit(p + r * samples_.ringDirections[i] + samples_.axialOffsets[i]);
  for (std::size_t j = 0; j < samples_.payloadPoints.size() && !(best < stopBelow); ++j)
    visit(p + samples_.payloadPoints[j]);
  return best;
}

ClearanceResult ShapeClearance::evaluate(const Eigen::Vector3d& p, double r, const Eigen::Matrix3d& R) const {
  ClearanceResult result;
  const double bound = lowerBound(p, r);
  if (bound > skipMargin_) {
    // The gradient of the bound itself, so the pair stays consistent.
    Eigen::Vector3d g;
    field_->distance(p, g);
    const double h = 0.5 * shape_.height;
    const double cylinderBound = std::sqrt(r * r + h * h);
    result.clearance = bound;
    result.dPosition = g;
    result.dRadius = cylinderBound >= payloadBoundingRadius_ ? -kSqrt3 * r / cylinderBound : 0.0;
    return result;
  }
  if (R.isIdentity(0.0)) {
    const LevelBound levels = levelBoundAt(p, r);
    if (levels.value > skipMargin_) {
      Eigen::Vector3d g;
      field_->distance(levels.centre, g);
      result.clearance = levels.value;
      result.dPosition = g;
      result.dRadius = levels.dRadius;
      return result;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  int bestIndex = -1;
  const std::size_t nCyl = samples_.ringDirections.size();
  for (std::size_t i = 0; i < nCyl; ++i) {
    const Eigen::Vector3d q = r * samples_.ringDirections[i] + samples_.axialOffsets[i];
    const double d = field_->distance(p + R * q);
    if (d < best) {
      best = d;
      bestIndex = static_cast<int>(i);
    }
  }
  for (std::size_t j = 0; j < samples_.payloadPoints.size(); ++j) {
    const double d = field_->distance(p + R * samples_.payloadPoints[j]);
    if (d < best) {
      best = d;
      bestIndex = static_cast<int>(nCyl + j);
    }
  }
  if (bestIndex < 0) return result;  // no sample points at all (cannot happen with N_theta >= 3)
  const std::size_t k = static_cast<std::size_t>(bestIndex);
  const bool onCylinder = k < nCyl;
  const Eigen::Vector3d q = onCylinder ? samples_.cylinderPoint(k, r) : samples_.payloadPoints[k - nCyl];
  Eigen::Vector3d g;
  result.clearance = field_->distance(p + R * q, g);
  result.dPosition = g;
  result.dRotation = g * q.transpose();
  result.dRadius = onCylinder ? g.dot(R * samples_.ringDirections[k]) : 0.0;
  result.activePoint = bestIndex;
  return result;
}

}  // namespace morphplan
