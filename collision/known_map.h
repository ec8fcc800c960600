#pragma once
// The map the robot builds from its own scans, and the pessimistic planning view of it.
//
// Two octrees at the scene resolution. The probabilistic one (octree()) is fed by OctoMap's
// own ray-casting update, OcTree::insertPointCloud: hits raise the log-odds of their voxel,
// every voxel a ray crosses is lowered. A voxel is Unknown while the tree has no node for it,
// then Occupied or Free by OcTree::isNodeOccupied. The pessimistic tree (planningScene()->octree)
// holds, over the voxel grid of the distance field (the bounds padded by one voxel), every
// voxel observed occupied plus every voxel whose centre lies inside the bounds and that is
// still unknown, at the clamping maximum; free voxels have no node or one at the clamping
// minimum. The distance field, the
// shape clearance and the FCL checker are all built on that one tree, so they agree voxel for
// voxel.
//
// After a scan only what changed is redone: the voxels the scan updated (OctoMap's own ray
// keys, one update per voxel, skipping voxels already known free: see insertScan) are re-read, the
// pessimistic tree is edited where the planning occupancy flipped, and DistanceField::update recomputes the
// values within the saturation distance of the box of flipped voxels (bit for bit a full rebuild).
// fcl::OcTree reads the octomap tree it shares on every query (its AABB is the whole key
// range, nothing about the content is cached), so the checker needs no rebuild.
//
// Mutation: insertScan edits the pessimistic tree, the field and hence everything handed out by
// planningScene(), field(), clearance() and checker() in place. Readers must not query them
// while insertScan runs, and must not keep references or pointers into them across it (the
// shared_ptrs themselves stay valid and keep pointing at the current map).
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "collision/body_shape.h"
#include "collision/distance_field.h"
#include "collision/fcl_checker.h"
#include "collision/shape_clearance.h"
#include "core/scene.h"

namespace morphplan {

/** What the map knows about one voxel. */
enum class VoxelKnowledge { Unknown, Free, Occupied };

/** What one insertScan did and how long it took. */
struct MapUpdateStats {
  /** Wall time of the whole update, s. */
  double totalS = 0.0;
  /** Wall time of the octree work: insertPointCloud, reading the changes, editing the
   *  pessimistic tree, s. */
  double octreeS = 0.0;
  /** Wall time of the incremental distance field update, s. */
  double fieldS = 0.0;
  /** Wall time of bringing the FCL checker in step (nothing to do: it reads the tree live), s. */
  double fclS = 0.0;
  /** Rays in the scan (hits + free ends). */
  std::size_t rays = 0;
  /** Grid voxels that became Occupied. */
  std::size_t newlyOccupied = 0;
  /** Grid voxels that became Free. */
  std::size_t newlyFree = 0;
  /** Whether any grid voxel's knowledge changed. */
  bool changed = false;
  /** Box of the voxels whose knowledge changed (voxel faces, world frame; when changed). */
  Eigen::Vector3d changedMin = Eigen::Vector3d::Zero(), changedMax = Eigen::Vector3d::Zero();
  /** Grid voxels whose planning occupancy flipped (what the field and FCL see). */
  std::size_t planningFlips = 0;
  /** Field voxels recomputed by the incremental update. */
  std::size_t fieldVoxelsRecomputed = 0;
};

/** The robot's map: probabilistic octree, knowledge, and the pessimistic planning models. */
class KnownMap {
 public:
  /** `prior` null: nothing known. Non-null: the prior map is known everywhere in `bounds`
   *  (occupied where it is occupied, free elsewhere), each voxel with the weight of one
   *  observation (the log-odds of one hit or one miss). InputError on a non-positive resolution
   *  or saturation distance or empty bounds. */
  KnownMap(const Bounds& bounds, double resolution, double fieldMaxDistanceM, BodyShape shape,
           std::shared_ptr<const octomap::OcTree> prior = nullptr);
  ~KnownMap();
  KnownMap(const KnownMap&) = delete;
  KnownMap& operator=(const KnownMap&) = delete;

  /** Inserts one scan from sensor `origin`: `hits` are returns (endpoint occupied), `freeEnds`
   *  rays with no return within `maxRangeM` (only the space up to max range is carved, whatever
   *  their length). As OcTree::insertPointCloud (OctoMap's ray keys, one update per voxel per
   *  scan, endpoints win over crossing rays), but only grid voxels are updated and a voxel
   *  already known free gets no further miss (so the cost follows the newly seen space, and a
   *  free voxel stays one hit from occupied). Non-finite points are skipped. InputError on a
   *  non-finite origin or a max range <= 0. Updates every model in place (see the file comment). */
  MapUpdateStats insertScan(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& hits,
                            const std::vector<Eigen::Vector3d>& freeEnds, double maxRangeM);
  /** Knowledge of the voxel holding p in the probabilistic map. */
  VoxelKnowledge knowledge(const Eigen::Vector3d& p) const;
  /** Fraction of the voxels with centre inside the bounds that are known. */
  double knownFraction() const;
  /** Pessimistic planning view: unknown counts as occupied. A Scene (bounds, resolution,
   *  octree = pessimistic tree, no start/goal) and models over it, all kept in step by insertScan. */
  ScenePtr planningScene() const;
  /** Distance field of the pessimistic tree (options.updatable, separable). */
  std::shared_ptr<const DistanceField> field() const;
  /** Full-shape clearance on field(). */
  ShapeClearancePtr clearance() const;
  /** Exact FCL checker on the pessimistic tree (one per thread: see FclCollisionChecker). */
  std::shared_ptr<FclCollisionChecker> checker() const;
  /** Optimistic view for the global guide: only voxels observed occupied block. */
  bool observedOccupied(const Eigen::Vector3d& p) const;
  /** The probabilistic map itself (for the viewer / logs). */
  std::shared_ptr<const octomap::OcTree> octree() const;
  /** Knowledge of the grid voxel holding p as kept by the map (an array read, no tree search;
   *  Unknown outside the grid). Equals knowledge(p) inside the grid. */
  VoxelKnowledge gridKnowledge(const Eigen::Vector3d& p) const;
  /** Knowledge of grid voxel (ix, iy, iz) as kept by the map (Unknown outside the grid). */
  VoxelKnowledge voxelKnowledge(int ix, int iy, int iz) const;
  /** Whether grid voxel (ix, iy, iz) is occupied in the planning view. */
  bool planningOccupied(int ix, int iy, int iz) const;

 private:
  std::size_t index(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(ix) * dims_.y() + iy) * dims_.z() + iz;
  }
  bool inGrid(const Eigen::Vector3i& v) const {
    return (v.array() >= 0).all() && (v.array() < dims_.array()).all();
  }
  Eigen::Vector3d centre(const Eigen::Vector3i& v) const { return origin_ + resolution_ * v.cast<double>(); }
  std::optional<std::size_t> gridIndex(const octomap::OcTreeKey& key) const {
    const Eigen::Vector3i v(static_cast<int>(key[0]) - 32768 - first_.x(),
                            static_cast<int>(key[1]) - 32768 - first_.y(),
                            static_cast<int>(key[2]) - 32768 - first_.z());
    if (!inGrid(v)) return std::nullopt;
    return index(v.x(), v.y(), v.z());
  }
  Eigen::Vector3i voxelOf(std::size_t i) const {
    const int z = static_cast<int>(i % dims_.z());
    const std::size_t xy = i / dims_.z();
    return {static_cast<int>(xy / dims_.y()), static_cast<int>(xy % dims_.y()), z};
  }
  octomap::OcTreeKey keyOf(const Eigen::Vector3i& v) const {
    return octomap::OcTreeKey(static_cast<octomap::key_type>(first_.x() + v.x() + 32768),
                              static_cast<octomap::key_type>(first_.y() + v.y() + 32768),
                              static_cast<octomap::key_type>(first_.z() + v.z() + 32768));
  }
  void applyPrior(const octomap::OcTree& prior);
  void buildPlanningTree();
  void setPlanning(const Eigen::Vector3i& v, bool occupied);

  Bounds bounds_;
  double resolution_ = 0.1;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // centre of grid voxel 0
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i first_ = Eigen::Vector3i::Zero();  // octree key of grid voxel 0 minus 2^15
  std::vector<std::uint8_t> state_;                  // per grid voxel: knowledge | inside << 2
  std::vector<std::uint32_t> seen_;                  // per grid voxel: the last scan that touched it
  std::uint32_t stamp_ = 0;
  std::size_t insideVoxels_ = 0, knownInside_ = 0;
  std::shared_ptr<octomap::OcTree> tree_, planning_;
  std::shared_ptr<Scene> scene_;
  std::shared_ptr<DistanceField> field_;
  ShapeClearancePtr clearance_;
  std::shared_ptr<FclCollisionChecker> checker_;
};

}  // namespace morphplan
