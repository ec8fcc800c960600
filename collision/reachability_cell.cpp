#include "collision/reachability_cell.h"

#include <algorithm>
#include <cmath>

namespace morphplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

ReachabilityCellTest::ReachabilityCellTest(const DistanceField& field, const Bounds& bounds,
                                           double bodyClearance, const ReachabilityOptions& options)
    : field_(field), res_(field.resolution()) {
  const double slack = std::max(0.0, options.occupancySlackM);
  // A centre c in the box of v is within sqrt(3)/2 res of v, and the distance is 1-Lipschitz.
  ballThreshold_ = bodyClearance - 0.5 * std::sqrt(3.0) * res_ - slack;
  // With the field at the octree's resolution its occupied voxels are the exact checker's
  // boxes, so a centre with positive clearance cannot lie in an occupied voxel.
  requireFree_ = slack == 0.0 && bodyClearance > 0.0;
  // Voxel i's box meets [bmin + c, bmax - c] on an axis (small tolerance: only loosens).
  const Eigen::Vector3d o = field.origin();
  const Eigen::Vector3i d = field.dimensions();
  for (int a = 0; a < 3; ++a) {
    const double lo = bounds.min[a] + bodyClearance, hi = bounds.max[a] - bodyClearance;
    lo_[a] = std::max(0, static_cast<int>(std::ceil((lo - 0.5 * res_ - o[a]) / res_ - 1e-9)));
    hi_[a] = std::min(d[a] - 1, static_cast<int>(std::floor((hi + 0.5 * res_ - o[a]) / res_ + 1e-9)));
  }
  segment_ = options.horizontalRadiusM > bodyClearance && slack == 0.0;
  if (!segment_) return;
  radius_ = options.horizontalRadiusM;
  subdivisions_ = std::max(1, options.centreSubdivisions);
  // Every point of the disc of radius r + ~1.2 res around v is then free: the segment passes.
  quickPass_ = radius_ + 1.25 * res_;
  // K directions over [0, pi): any direction is within pi / (2K) of one; K keeps the endpoint's
  // angular smear r * angle within half a centre sub-square.
  const int k = std::max(1, static_cast<int>(std::ceil(kPi * subdivisions_ * radius_ / res_)));
  const double angle = kPi / (2.0 * k);
  chord_ = 2.0 * std::sin(0.5 * angle);
  for (int i = 0; i < k; ++i) {
    const double theta = (i + 0.5) * kPi / k;
    directions_.emplace_back(std::cos(theta), std::sin(theta));
  }
  // Endpoints first: they fail first near an obstacle.
  for (double s = radius_; s > 0.0; s -= 0.5 * res_) {
    offsets_.push_back(s);
    offsets_.push_back(-s);
  }
}

Eigen::Vector3i ReachabilityCellTest::voxelOf(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d f = (p - field_.origin()) / res_;
  return Eigen::Vector3i(static_cast<int>(std::lround(f.x())), static_cast<int>(std::lround(f.y())),
                         static_cast<int>(std::lround(f.z())));
}

bool ReachabilityCellTest::ballPasses(const Eigen::Vector3i& v) const {
  const double s = field_.voxelDistance(v.x(), v.y(), v.z());
  // The stored value at a free voxel centre is never below its exact distance to the occupied
  // boxes (distance_field.h: d_out - res/2).
  if (s < ballThreshold_) return false;
  return !requireFree_ || s > 0.0;
}

bool ReachabilityCellTest::segmentPasses(const Eigen::Vector3i& v) const {
  if (field_.voxelDistance(v.x(), v.y(), v.z()) >= quickPass_) return true;
  // Neighbouring voxels along a wall pass with the same direction: try the last success first.
  if (segmentFrom(v, lastPass_.a, lastPass_.b, lastPass_.k)) return true;
  for (std::size_t k = 0; k < directions_.size(); ++k)
    for (int a = 0; a < subdivisions_; ++a)
      for (int b = 0; b < subdivisions_; ++b)
        if (segmentFrom(v, a, b, k)) {
          lastPass_ = {a, b, k};
          return true;
        }
  return false;
}

bool ReachabilityCellTest::segmentFrom(const Eigen::Vector3i& v, int a, int b, std::size_t k) const {
  const double sub = res_ / subdivisions_;
  const Eigen::Vector2d qLo = (field_.origin().head<2>() + res_ * v.head<2>().cast<double>()).array() -
                              0.5 * res_ + Eigen::Array2d(a * sub, b * sub);
  const Eigen::Vector2d qHi = qLo.array() + sub;
  for (double s : offsets_) {
    const Eigen::Vector2d shift = s * directions_[k];
    const double smear = std::abs(s) * chord_;
    if (!anyFreeVoxel(qLo + shift - Eigen::Vector2d::Constant(smear),
                      qHi + shift + Eigen::Vector2d::Constant(smear), v.z()))
      return false;
  }
  return true;
}

bool ReachabilityCellTest::anyFreeVoxel(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int iz) const {
  const Eigen::Vector2d o = field_.origin().head<2>();
  // Closed boxes: an edge shared with the next voxel takes it in too (only loosens the test).
  const int x0 = static_cast<int>(std::floor((lo.x() - o.x()) / res_ + 0.5));
  const int x1 = static_cast<int>(std::floor((hi.x() - o.x()) / res_ + 0.5));
  const int y0 = static_cast<int>(std::floor((lo.y() - o.y()) / res_ + 0.5));
  const int y1 = static_cast<int>(std::floor((hi.y() - o.y()) / res_ + 0.5));
  for (int ix = x0; ix <= x1; ++ix)
    for (int iy = y0; iy <= y1; ++iy)
      // Outside the grid reads maxDistance: free (only loosens).
      if (field_.voxelDistance(ix, iy, iz) > 0.0) return true;
  return false;
}

}  // namespace morphplan
