#pragma once
// Obstacle-aware distance-to-go for the kinodynamic A* heuristic: a shortest-path search from the
// goal over a coarse 26-connected grid of the scene bounds, through the cells where the smallest
// allowed body fits, with step costs that grow where only a shrunken body fits (see
// docs/FRONTENDS.md, "Guide heuristic"). Its descent path also locates the narrow passages
// (narrow_passage.h). The search is lazy: a reverse A* towards the start, resumed whenever a
// block is asked for that it has not settled yet, so its work and memory follow the corridor
// between start and goal rather than the bounds; the answers are those of a full Dijkstra.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <queue>
#include <utility>
#include <vector>

#include "collision/distance_field.h"
#include "core/scene.h"
#include "plugins/frontends/guide_blocks.h"

namespace morphplan {

/** How the guide labels its blocks. */
enum class GuideStrategy {
  /** Lazy when the start-goal corridor is a small part of the grid, eager otherwise. */
  Auto,
  /** The aimed, resumable search (blocks opened and labelled on demand). */
  Lazy,
  /** Every block opened and labelled at build (Dial's buckets, no heuristic). */
  Eager,
};

/** Geodesic distance-to-go on a coarse grid, in two levels: openness on cells of `resolution`,
 *  the search on blocks of 2 x 2 x 2 cells whose connections follow the cells (two blocks are
 *  joined when an open cell of one touches an open cell of the other), so the search runs on
 *  8x fewer nodes without leaking through walls thinner than a block.
 *
 *  Laziness: blocks are opened (guide_blocks.h) and labelled only when the search reaches them.
 *  The search is an A* from the goal's block whose heuristic is 0.998 x the 26-connected grid
 *  distance to the start's block (consistent, so every block it settles carries its exact
 *  Dijkstra label, bit for bit: the labels are the unique fixed point of the float relaxation);
 *  a query of a block not settled yet resumes it until that block is settled (or the search is
 *  exhausted: not reached). When that corridor would cover most of the grid anyway (a scene
 *  that is itself a corridor, planned end to end) the Auto strategy labels every block at build
 *  instead (memory order, Dial's buckets: several times cheaper per block); same labels. The
 *  queries are const (the answers do not depend on what was settled before) but update the lazy
 *  state: one thread per guide. */
class GuideDistanceField {
 public:
  /** Sets the guide up and settles the start's block: a cell is open when its clearance estimate
   *  is >= minClearance - tolerance; the estimate is the signed distance at the cell centre, or,
   *  when that is within reach of the threshold, the largest stored field value among the field
   *  voxels within a quarter cell of its centre (so a slot narrower than a cell is found). Blocks
   *  far from obstacles are decided from their centre alone. The search starts at the goal's
   *  block; steps cost their Euclidean length times the entered block's factor from `costs`
   *  (>= 1, from the block's best open cell). `start` aims the search (without it: a plain
   *  Dijkstra, still resumable). The field must outlive the guide's queries.
   *  @param resolution cell size, m (> 0); blocks are twice that. */
  void build(const DistanceField& field, const Bounds& bounds, const Eigen::Vector3d& goal, double resolution,
             double minClearance, double tolerance, const GuideCostModel& costs = {},
             const std::optional<Eigen::Vector3d>& start = std::nullopt);
  /** Labelling strategy of the next build() (default Auto; the labels are the same either way). */
  void setStrategy(GuideStrategy strategy) { strategy_ = strategy; }
  /** Points whose blocks the next build() treats as closed (every cell), the goal's block
   *  excepted: the guide's repair of a gap that its openness test admits but no body passes
   *  (narrow_passage.h, `blocked`). Empty by default. */
  void setClosedBlocks(std::vector<Eigen::Vector3d> points) { closedPoints_ = std::move(points); }
  /** Whether the next build() may keep the block openness of the last one when its field and
   *  parameters are the same (GuideBlocks::reset): the caller promises the field has not changed
   *  since. The labels are the same either way. */
  void setKeepOpenness(bool keep) { keepOpenness_ = keep; }
  /** Lower-bound-style distance from p to the goal through open cells: the cell's grid distance
   *  minus one cell diagonal (p and the goal lie anywhere in their cells), at least 0. Negative
   *  (-1) when p's cell is outside the grid or was not reached. With a radius penalty it is a
   *  cost in metres-equivalent (>= the plain geodesic length). */
  double distance(const Eigen::Vector3d& p) const;
  /** Raw grid distance of block (ix, iy, iz); +inf when not reached or outside. */
  double cellDistance(int ix, int iy, int iz) const;
  /** Clearance estimate of the best open cell of the block holding p; -inf outside or closed. */
  double cellClearance(const Eigen::Vector3d& p) const;
  /** Open-cell mask of block (ix, iy, iz), bit (x << 2 | y << 1 | z) (the goal's block counts as
   *  all open); 0 outside. */
  unsigned char cellMask(int ix, int iy, int iz) const;
  /** Step factor of entering block (ix, iy, iz) (>= 1); 1 outside. */
  double stepFactor(int ix, int iy, int iz) const;
  /** Steepest-descent path from p's block to the goal's block (p's block first), one point per
   *  block: the mean of its open cells' centres. Empty when p's block was not reached. */
  std::vector<Eigen::Vector3d> descentPath(const Eigen::Vector3d& p) const;
  /** Blocks per axis. */
  const Eigen::Vector3i& dimensions() const { return blocks_.dimensions(); }
  /** Number of open cells (not blocks) among the blocks opened so far. */
  std::size_t openCells() const { return blocks_.openCells(); }
  /** Blocks opened so far (their openness computed) and settled so far (label final). */
  std::size_t openedBlocks() const { return blocks_.openedBlocks(); }
  std::size_t settledBlocks() const { return settled_; }
  /** Bytes held by the blocks and the search queue. */
  std::size_t memoryBytes() const { return blocks_.memoryBytes() + queueCapacity_ * sizeof(Entry); }
  /** Wall time of build() plus every resumed search so far, s. */
  double buildTimeS() const { return buildTimeS_; }
  /** True after a successful build. */
  bool valid() const { return valid_; }
  /** Block size (twice the cell size), m. */
  double resolution() const { return res_; }

 private:
  struct Entry {  // 16 bytes: the heap moves them a lot
    double f;
    std::uint16_t x, y, z;  // block coordinates
  };
  struct Later {  // priority: lowest f, then the lowest coordinates (deterministic)
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.x != b.x) return a.x > b.x;
      if (a.y != b.y) return a.y > b.y;
      return a.z > b.z;
    }
  };
  // The label of block c once settled; +inf when it is not reached, or (bound given) when the
  // search proves its label >= bound without settling it.
  double settle(const Eigen::Vector3i& c, double bound = std::numeric_limits<double>::infinity()) const;
  // Settles the queue's best block and relaxes its neighbours.
  void settleNext() const;
  // Share of the grid in a box around the goal's block g and the start's block.
  double corridorShare(const Eigen::Vector3i& g) const;
  // Labels every block reachable from the goal's block g (the eager strategy).
  void settleAll(const Eigen::Vector3i& g) const;
  // Heuristic of block c: 0.998 x the 26-connected grid distance to the start's block.
  double towardsStart(const Eigen::Vector3i& c) const;
  // Queues block c with its label.
  void push(const Eigen::Vector3i& c, float label) const;
  bool inside(const Eigen::Vector3i& c) const;
  bool cellOf(const Eigen::Vector3d& p, Eigen::Vector3i& c) const;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // min corner of block (0, 0, 0)
  double res_ = 0.4, diag_ = 0.0;                     // block size and diagonal
  float step_[26] = {};                               // Euclidean length of each block step
  double hStep_[3] = {};                              // heuristic per straight, face, space diagonal
  bool valid_ = false, aimed_ = false;
  GuideStrategy strategy_ = GuideStrategy::Auto;
  std::vector<Eigen::Vector3d> closedPoints_;         // setClosedBlocks
  bool keepOpenness_ = false;                         // setKeepOpenness
  Eigen::Vector3i target_ = Eigen::Vector3i::Zero();  // the start's block (aimed_)
  mutable GuideBlocks blocks_;
  mutable std::priority_queue<Entry, std::vector<Entry>, Later> queue_;
  mutable std::size_t settled_ = 0, queueCapacity_ = 0;
  mutable double buildTimeS_ = 0.0;
};

}  // namespace morphplan
