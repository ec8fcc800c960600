#pragma once
// The global guide of the flight loop: a voxel-grid A* towards the final goal over the
// OPTIMISTIC view of the known map (only voxels observed occupied block, inflated by the
// smallest radius the pipeline may fly at), and the local goal on it: the point `horizon_m`
// ahead, pulled back to the last point in known free space where the body fits at rest in the
// PESSIMISTIC view (unknown = occupied). The receding-horizon replanner plans to that point.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/scene.h"

namespace morphplan {

/** The optimistic occupancy grid the guide searches, kept in step with the observed obstacles. */
class GlobalGuide {
 public:
  /** A grid over `bounds` at `resolution` (the known map's); cells within `inflationM` of an
   *  observed-occupied voxel, or of a face of the bounds (the body may not leave them), are
   *  blocked. */
  GlobalGuide(const Bounds& bounds, double resolution, double inflationM);

  /** Makes steps into cells that are not known free cost `unknownCostFactor` times their length
   *  (>= 1), so that the guide prefers space the sensor has seen over space it merely assumes
   *  free; `knownFree` is asked for cell centres. Without it (the default) every free cell costs
   *  its length. */
  void setKnowledge(std::function<bool(const Eigen::Vector3d&)> knownFree, double unknownCostFactor);

  /** Marks the voxel containing `p` observed occupied; returns true when it was not before
   *  (a newly revealed obstacle voxel). Points outside the bounds are ignored. */
  bool markOccupied(const Eigen::Vector3d& p);
  /** Number of voxels marked occupied. */
  std::size_t occupiedCount() const { return occupiedCount_; }
  /** True when the cell of `p` is blocked (inflated obstacle or outside the bounds). */
  bool blocked(const Eigen::Vector3d& p) const;
  /** Centre of the voxel containing `p`. */
  Eigen::Vector3d voxelCentre(const Eigen::Vector3d& p) const;

  /** Weighted A* (26-neighbourhood, Euclidean costs, heuristic weight 2) from `start` to `goal` through free
   *  cells, at most `maxExpansions` expansions; a blocked start is first moved to the nearest
   *  free cell within 0.5 m. Returns the cell centres from start to goal with `start` and
   *  `goal` themselves at the ends, or nothing when no path was found. */
  std::optional<std::vector<Eigen::Vector3d>> path(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                                   std::size_t maxExpansions = 2000000) const;

 private:
  std::int64_t index(const Eigen::Vector3i& c) const;
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;
  bool inside(const Eigen::Vector3i& c) const;
  Eigen::Vector3d centre(const Eigen::Vector3i& c) const;
  std::optional<Eigen::Vector3i> nearestFree(const Eigen::Vector3i& c) const;

  Bounds bounds_;
  double resolution_;
  Eigen::Vector3i dims_;
  std::vector<std::uint8_t> occupied_;
  /** Per cell: how many occupied voxels lie within the inflation radius. */
  std::vector<std::uint16_t> blockCount_;
  std::vector<Eigen::Vector3i> kernel_;
  std::size_t occupiedCount_ = 0;
  std::function<bool(const Eigen::Vector3d&)> knownFree_;
  double unknownCostFactor_ = 1.0;
};

/** A local goal: where the next plan ends, at rest. */
struct LocalGoal {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.0;
  /** True when it is the final goal itself. */
  bool final = false;
};

/** Picks the local goal on `guidePath` (from the start): walks it up to `horizonM` of arc
 *  length or the first point not known free (`knownFree`), and returns the farthest point
 *  walked where `fits(p, r)` holds for some radius in [rLow, rHigh] (the largest such radius,
 *  tried in `radiusSteps` steps from rHigh down). The final goal (the path's last point) is
 *  returned as final when reached. Nothing when no walked point fits. */
std::optional<LocalGoal> pickLocalGoal(const std::vector<Eigen::Vector3d>& guidePath, double horizonM,
                                       double rLow, double rHigh,
                                       const std::function<bool(const Eigen::Vector3d&)>& knownFree,
                                       const std::function<bool(const Eigen::Vector3d&, double)>& fits,
                                       double stepM = 0.05, int radiusSteps = 5);

/** The first point on `guidePath` (walked in `stepM` steps from the start, up to `horizonM` of
 *  arc length) that is not `knownFree`, or nothing. */
std::optional<Eigen::Vector3d> firstNotKnownFree(const std::vector<Eigen::Vector3d>& guidePath,
                                                 double horizonM,
                                                 const std::function<bool(const Eigen::Vector3d&)>& knownFree,
                                                 double stepM = 0.05);

}  // namespace morphplan
