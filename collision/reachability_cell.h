#pragma once
// The test a voxel must pass to join the reachability floods (collision/reachability.h): a
// necessary condition for a collision-free body pose whose centre lies in the voxel's box, so
// a rejected voxel provably holds no such centre. Why each part is necessary:
// docs/FRONTENDS.md, "Reachability pre-check".
#include <Eigen/Core>
#include <vector>

#include "collision/distance_field.h"
#include "collision/reachability.h"
#include "core/scene.h"

namespace morphplan {

/** The per-voxel necessary condition of the reachability check (one per check: it remembers
 *  the last passing choice, so it is not thread-safe). */
class ReachabilityCellTest {
 public:
  /** For a body whose centre needs `bodyClearance` from every occupied voxel, inside `bounds`;
   *  options.horizontalRadiusM > bodyClearance adds the horizontal-diameter test. */
  ReachabilityCellTest(const DistanceField& field, const Bounds& bounds, double bodyClearance,
                       const ReachabilityOptions& options);

  /** Voxel whose box contains p (nearest centre), possibly outside the grid. */
  Eigen::Vector3i voxelOf(const Eigen::Vector3d& p) const;
  /** Inside the grid and its box meets the bounds shrunk by the body clearance (the centre of
   *  a pose whose body stays inside the bounds lies there). */
  bool inRegion(const Eigen::Vector3i& v) const {
    return v.x() >= lo_.x() && v.y() >= lo_.y() && v.z() >= lo_.z() && v.x() <= hi_.x() && v.y() <= hi_.y() &&
           v.z() <= hi_.z();
  }
  /** Whether some voxel can hold a body centre at all. */
  bool regionNonEmpty() const { return (lo_.array() <= hi_.array()).all(); }
  /** The necessary condition: clearance ball, then (when enabled) the horizontal diameter. */
  bool passes(const Eigen::Vector3i& v) const { return ballPasses(v) && (!segment_ || segmentPasses(v)); }

 private:
  bool ballPasses(const Eigen::Vector3i& v) const;
  bool segmentPasses(const Eigen::Vector3i& v) const;
  /** Whether the centre sub-square (a, b) of voxel v and direction k pass every sample. */
  bool segmentFrom(const Eigen::Vector3i& v, int a, int b, std::size_t k) const;
  /** Whether some voxel of layer iz whose box meets [lo, hi] (x, y) is free. */
  bool anyFreeVoxel(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int iz) const;

  const DistanceField& field_;
  double res_ = 0.1, ballThreshold_ = 0.0, radius_ = 0.0, quickPass_ = 0.0;
  int subdivisions_ = 1;
  bool segment_ = false, requireFree_ = true;
  Eigen::Vector3i lo_, hi_;
  /** Unit directions (cos, sin) covering [0, pi) to within angle_ each. */
  std::vector<Eigen::Vector2d> directions_;
  /** Chord 2 sin(angle/2) of the largest angle between a direction and the nearest of directions_. */
  double chord_ = 0.0;
  /** Offsets s along the segment, endpoints first. */
  std::vector<double> offsets_;
  /** Centre sub-square and direction of the last voxel that passed the segment test. */
  struct Choice {
    int a = 0, b = 0;
    std::size_t k = 0;
  };
  mutable Choice lastPass_;
};

}  // namespace morphplan
