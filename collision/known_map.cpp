// The known map: the probabilistic octree, the per-voxel knowledge grid, the pessimistic
// planning tree and the models over it, updated from OctoMap's change detection.
#include "collision/known_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "collision/tiled_occupancy.h"
#include "core/errors.h"

namespace morphplan {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr std::uint8_t kKnowledgeMask = 3, kInside = 4;

std::uint8_t code(VoxelKnowledge k) {
  return static_cast<std::uint8_t>(k);
}

// Unknown counts as occupied inside the bounds; outside them only what was seen occupied.
bool planningOccupiedState(std::uint8_t s) {
  const auto k = static_cast<VoxelKnowledge>(s & kKnowledgeMask);
  return k == VoxelKnowledge::Occupied || (k == VoxelKnowledge::Unknown && (s & kInside) != 0);
}

VoxelKnowledge nodeKnowledge(const octomap::OcTree& tree, const octomap::OcTreeNode* node) {
  if (!node) return VoxelKnowledge::Unknown;
  return tree.isNodeOccupied(node) ? VoxelKnowledge::Occupied : VoxelKnowledge::Free;
}

// Grows the voxel box [lo, hi] (inclusive) by v.
void grow(Eigen::Vector3i& lo, Eigen::Vector3i& hi, bool& any, const Eigen::Vector3i& v) {
  lo = any ? lo.cwiseMin(v) : v;
  hi = any ? hi.cwiseMax(v) : v;
  any = true;
}

}  // namespace

KnownMap::KnownMap(const Bounds& bounds, double resolution, double fieldMaxDistanceM, BodyShape shape,
                   std::shared_ptr<const octomap::OcTree> prior)
    : bounds_(bounds), resolution_(resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("known map", "resolution must be positive");
  if (!(fieldMaxDistanceM > 0.0) || !std::isfinite(fieldMaxDistanceM))
    throw InputError("known map", "field max distance must be positive");
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || !(bounds.max.array() > bounds.min.array()).all())
    throw InputError("known map", "bounds must be finite with max > min");
  // The grid of the distance field: voxel centres at (k + 1/2) res, one voxel of padding.
  Eigen::Vector3i last;
  for (int a = 0; a < 3; ++a) {
    first_[a] = static_cast<int>(std::floor(bounds.min[a] / resolution)) - 1;
    last[a] = static_cast<int>(std::floor(bounds.max[a] / resolution)) + 1;
  }
  dims_ = last - first_ + Eigen::Vector3i::Ones();
  origin_ = (first_.cast<double>().array() + 0.5).matrix() * resolution;
  state_.assign(static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z(), code(VoxelKnowledge::Unknown));
  for (int x = 0; x < dims_.x(); ++x)
    for (int y = 0; y < dims_.y(); ++y)
      for (int z = 0; z < dims_.z(); ++z)
        if (bounds.contains(centre({x, y, z}))) {
          state_[index(x, y, z)] |= kInside;
          ++insideVoxels_;
        }

  tree_ = std::make_shared<octomap::OcTree>(resolution);
  const octomap::OcTreeKey k0 = tree_->coordToKey(origin_.x(), origin_.y(), origin_.z());
  for (int a = 0; a < 3; ++a)
    if (static_cast<int>(k0[a]) - 32768 != first_[a])
      throw std::logic_error("known map: grid not aligned with the octree keys");
  if (prior) applyPrior(*prior);
  seen_.assign(state_.size(), 0u);
  buildPlanningTree();

  scene_ = std::make_shared<Scene>();
  scene_->name = "known_map";
  scene_->bounds = bounds;
  scene_->resolution = resolution;
  scene_->octree = planning_;
  DistanceFieldOptions options;
  options.maxDistance = fieldMaxDistanceM;
  options.updatable = true;
  field_ = std::make_shared<DistanceField>(*planning_, bounds, resolution, options);
  if (field_->dimensions() != dims_ || (field_->origin() - origin_).norm() > 1e-9 * resolution)
    throw std::logic_error("known map: field grid differs from the map grid");
  clearance_ = std::make_shared<const ShapeClearance>(field_, shape);
  checker_ = std::make_shared<FclCollisionChecker>(*scene_, shape);
}

KnownMap::~KnownMap() = default;

// Every voxel inside the bounds becomes known: occupied where the prior (rasterised like the
// field does it) is occupied, free elsewhere, with the log-odds of one hit or one miss, so the
// prior weighs as one observation and a single scan can contradict it (a wall not in the prior).
void KnownMap::applyPrior(const octomap::OcTree& prior) {
  const TiledOccupancy occupancy(prior, origin_, dims_, resolution_, 5);
  VoxelBox all;
  all.dims = dims_;
  std::vector<std::uint8_t> occ(all.count());
  occupancy.extract(all, occ.data());
  const float hi = tree_->getProbHitLog(), lo = tree_->getProbMissLog();
  for (int x = 0; x < dims_.x(); ++x)
    for (int y = 0; y < dims_.y(); ++y)
      for (int z = 0; z < dims_.z(); ++z) {
        std::uint8_t& s = state_[index(x, y, z)];
        if ((s & kInside) == 0) continue;
        const bool occupied = occ[index(x, y, z)] != 0;
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(first_.x() + x + 32768),
                                     static_cast<octomap::key_type>(first_.y() + y + 32768),
                                     static_cast<octomap::key_type>(first_.z() + z + 32768));
        tree_->setNodeValue(key, occupied ? hi : lo, true);
        s = static_cast<std::uint8_t>(kInside |
                                      code(occupied ? VoxelKnowledge::Occupied : VoxelKnowledge::Free));
        ++knownInside_;
      }
  tree_->updateInnerOccupancy();
  tree_->prune();
}

void KnownMap::buildPlanningTree() {
  planning_ = std::make_shared<octomap::OcTree>(resolution_);
  const float hi = planning_->getClampingThresMaxLog();
  for (int x = 0; x < dims_.x(); ++x)
    for (int y = 0; y < dims_.y(); ++y)
      for (int z = 0; z < dims_.z(); ++z)
        if (planningOccupiedState(state_[index(x, y, z)]))
          planning_->setNodeValue(octomap::OcTreeKey(static_cast<octomap::key_type>(first_.x() + x + 32768),
                                                     static_cast<octomap::key_type>(first_.y() + y + 32768),
                                                     static_cast<octomap::key_type>(first_.z() + z + 32768)),
                                  hi, true);
  planning_->updateInnerOccupancy();
  planning_->prune();
}

// Occupied voxels are nodes at the clamping maximum, carved ones nodes at the clamping minimum
// (FCL skips them as free; the field ignores them as not occupied). Carved voxels are not
// deleted: OcTree::deleteNode leaks, and asserts on, an emptied parent's child array.
void KnownMap::setPlanning(const Eigen::Vector3i& v, bool occupied) {
  planning_->setNodeValue(
      keyOf(v), occupied ? planning_->getClampingThresMaxLog() : planning_->getClampingThresMinLog(), false);
}

// One scan, the way OcTree::insertPointCloud does it (OctoMap's own ray keys, computeRayKeys;
// one update per voxel per scan; an endpoint's voxel is occupied and wins over every ray
// crossing it; a ray longer than the max range is carved up to it and marks nothing), except:
// only grid voxels are updated, and a voxel the map already knows to be free gets no further
// miss. The second keeps the update proportional to the newly seen space rather than to the
// whole frustum (a dense depth image crosses ~10^5 voxels per scan, almost all known free after
// the first scans), and is on the safe side: a known-free voxel stays one hit from occupied.
MapUpdateStats KnownMap::insertScan(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& hits,
                                    const std::vector<Eigen::Vector3d>& freeEnds, double maxRangeM) {
  if (!origin.allFinite()) throw InputError("scan", "sensor origin must be finite");
  if (!(maxRangeM > 0.0) || !std::isfinite(maxRangeM)) throw InputError("scan", "max range must be positive");
  const auto t0 = Clock::now();
  MapUpdateStats stats;
  stats.rays = hits.size() + freeEnds.size();
  if (++stamp_ == 0) {  // wrapped: forget every old stamp
    std::fill(seen_.begin(), seen_.end(), 0u);
    stamp_ = 1;
  }
  const octomap::point3d o(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                           static_cast<float>(origin.z()));
  // Rays: (end, whether the end is a return within range). Returns first, so they win.
  std::vector<octomap::point3d> ends;
  std::vector<std::size_t> occupiedVoxels, freeVoxels;
  ends.reserve(stats.rays);
  for (const Eigen::Vector3d& p : hits) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d d = p - origin;
    if (d.norm() > maxRangeM) {  // as insertPointCloud: only the space up to max range is free
      const Eigen::Vector3d e = origin + d * (maxRangeM / d.norm());
      ends.emplace_back(static_cast<float>(e.x()), static_cast<float>(e.y()), static_cast<float>(e.z()));
      continue;
    }
    const octomap::point3d e(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    ends.push_back(e);
    octomap::OcTreeKey key;
    if (!tree_->coordToKeyChecked(e, key)) continue;
    const std::optional<std::size_t> i = gridIndex(key);
    if (!i || seen_[*i] == stamp_) continue;
    seen_[*i] = stamp_;
    occupiedVoxels.push_back(*i);
  }
  for (const Eigen::Vector3d& p : freeEnds) {
    const Eigen::Vector3d d = p - origin;
    const double n = d.norm();
    if (!(n > 0.0) || !std::isfinite(n)) continue;
    const Eigen::Vector3d e = origin + d * (maxRangeM / n);
    ends.emplace_back(static_cast<float>(e.x()), static_cast<float>(e.y()), static_cast<float>(e.z()));
  }
  octomap::KeyRay ray;
  for (const octomap::point3d& e : ends) {
    if (!tree_->computeRayKeys(o, e, ray)) continue;  // leaves the octree's key range
    for (const octomap::OcTreeKey& key : ray) {
      const std::optional<std::size_t> i = gridIndex(key);
      if (!i || seen_[*i] == stamp_) continue;
      seen_[*i] = stamp_;
      if (static_cast<VoxelKnowledge>(state_[*i] & kKnowledgeMask) != VoxelKnowledge::Free)
        freeVoxels.push_back(*i);
    }
  }

  Eigen::Vector3i kLo, kHi, pLo, pHi;
  bool anyPlanning = false;
  const auto apply = [&](std::size_t i, bool hit) {
    const Eigen::Vector3i v = voxelOf(i);
    const octomap::OcTreeKey key = keyOf(v);
    const VoxelKnowledge now = nodeKnowledge(*tree_, tree_->updateNode(key, hit, false));
    std::uint8_t& s = state_[i];
    const auto before = static_cast<VoxelKnowledge>(s & kKnowledgeMask);
    if (now == before) return;
    grow(kLo, kHi, stats.changed, v);
    stats.newlyOccupied += now == VoxelKnowledge::Occupied;
    stats.newlyFree += now == VoxelKnowledge::Free;
    if ((s & kInside) && before == VoxelKnowledge::Unknown) ++knownInside_;
    const bool wasOccupied = planningOccupiedState(s);
    s = static_cast<std::uint8_t>((s & kInside) | code(now));
    const bool isOccupied = planningOccupiedState(s);
    if (wasOccupied == isOccupied) return;
    setPlanning(v, isOccupied);
    grow(pLo, pHi, anyPlanning, v);
    ++stats.planningFlips;
  };
  for (const std::size_t i : occupiedVoxels) apply(i, true);
  for (const std::size_t i : freeVoxels) apply(i, false);
  if (stats.changed) {
    stats.changedMin = centre(kLo) - Eigen::Vector3d::Constant(0.5 * resolution_);
    stats.changedMax = centre(kHi) + Eigen::Vector3d::Constant(0.5 * resolution_);
  }
  const auto t1 = Clock::now();
  stats.octreeS = std::chrono::duration<double>(t1 - t0).count();
  if (anyPlanning) {
    VoxelBox box;
    box.lo = pLo;
    box.dims = pHi - pLo + Eigen::Vector3i::Ones();
    stats.fieldVoxelsRecomputed = field_->update(*planning_, box);
  }
  const auto t2 = Clock::now();
  stats.fieldS = std::chrono::duration<double>(t2 - t1).count();
  // FCL: fcl::OcTree holds planning_ and reads it on every query; nothing to bring in step.
  stats.fclS = secondsSince(t2);
  stats.totalS = secondsSince(t0);
  return stats;
}

VoxelKnowledge KnownMap::knowledge(const Eigen::Vector3d& p) const {
  if (!p.allFinite()) return VoxelKnowledge::Unknown;
  return nodeKnowledge(*tree_, tree_->search(p.x(), p.y(), p.z()));
}

double KnownMap::knownFraction() const {
  return insideVoxels_ ? static_cast<double>(knownInside_) / static_cast<double>(insideVoxels_) : 0.0;
}

ScenePtr KnownMap::planningScene() const {
  return scene_;
}

std::shared_ptr<const DistanceField> KnownMap::field() const {
  return field_;
}

ShapeClearancePtr KnownMap::clearance() const {
  return clearance_;
}

std::shared_ptr<FclCollisionChecker> KnownMap::checker() const {
  return checker_;
}

bool KnownMap::observedOccupied(const Eigen::Vector3d& p) const {
  return knowledge(p) == VoxelKnowledge::Occupied;
}

std::shared_ptr<const octomap::OcTree> KnownMap::octree() const {
  return tree_;
}

VoxelKnowledge KnownMap::gridKnowledge(const Eigen::Vector3d& p) const {
  if (!p.allFinite()) return VoxelKnowledge::Unknown;
  const Eigen::Vector3d v = (p / resolution_).array().floor();
  if ((v.array().abs() > 1e9).any()) return VoxelKnowledge::Unknown;
  return voxelKnowledge(static_cast<int>(v.x()) - first_.x(), static_cast<int>(v.y()) - first_.y(),
                        static_cast<int>(v.z()) - first_.z());
}

VoxelKnowledge KnownMap::voxelKnowledge(int ix, int iy, int iz) const {
  if (!inGrid({ix, iy, iz})) return VoxelKnowledge::Unknown;
  return static_cast<VoxelKnowledge>(state_[index(ix, iy, iz)] & kKnowledgeMask);
}

bool KnownMap::planningOccupied(int ix, int iy, int iz) const {
  return inGrid({ix, iy, iz}) && planningOccupiedState(state_[index(ix, iy, iz)]);
}

}  // namespace morphplan
