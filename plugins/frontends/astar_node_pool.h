#pragma once
// Fixed-capacity node storage and the closed/open bookkeeping of the kinodynamic A*:
// nodes live in one vector (indices, no per-node allocation), keyed by their position voxel
// and radius bin so one search state stands for each cell (hybrid A*).
#include <Eigen/Core>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <vector>

namespace morphplan {

/** A search node: the 8-D state and how it was reached. */
struct AStarNode {
  /** Position and radius (x, y, z, r). */
  Eigen::Vector4d p = Eigen::Vector4d::Zero();
  /** Velocity and radius rate. */
  Eigen::Vector4d v = Eigen::Vector4d::Zero();
  /** Control and duration of the primitive from the parent. */
  Eigen::Vector4d input = Eigen::Vector4d::Zero();
  double duration = 0.0;
  /** Scene time at the node: the problem's start time plus the durations flown to it, s. */
  double time = 0.0;
  /** Cost from the start and estimated total. */
  double g = 0.0, f = 0.0;
  /** Parent index, -1 for the start. */
  int parent = -1;
  /** Closed-set key. */
  std::uint64_t key = 0;
  bool closed = false;
  /** Whether the primitive from the parent has been collision-checked (lazy checking). */
  bool checked = true;
  /** Index of the macro edge (passage shot + segment) that reached this node, -1 for a primitive. */
  int macro = -1;
};

/** Node storage with a cell index and a lazy-deletion open queue. */
class AStarNodePool {
 public:
  /** @param capacity maximum number of nodes (max_nodes). */
  explicit AStarNodePool(std::size_t capacity);
  /** Adds a node; -1 when the pool is full. */
  int add(const AStarNode& node);
  /** Node by index. */
  AStarNode& operator[](int i) { return nodes_[static_cast<std::size_t>(i)]; }
  const AStarNode& operator[](int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  /** Index of the node holding `key`, or -1. */
  int find(std::uint64_t key) const;
  /** Drops the cell index entry of `key` when it points at node `index` (a node found invalid
   *  on expansion), so the cell can be reached again by another primitive. */
  void forget(std::uint64_t key, int index);
  /** Pushes (or re-pushes after an improvement) a node into the open queue. */
  void pushOpen(int index);
  /** Pops the open node with the lowest f (skipping stale entries); -1 when empty. */
  int popOpen();
  /** Number of nodes allocated. */
  std::size_t size() const { return nodes_.size(); }
  /** Capacity. */
  std::size_t capacity() const { return capacity_; }

 private:
  struct Entry {
    double f;
    int index;
    bool operator>(const Entry& o) const { return f > o.f || (f == o.f && index > o.index); }
  };
  std::size_t capacity_;
  std::vector<AStarNode> nodes_;
  std::unordered_map<std::uint64_t, int> index_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
};

}  // namespace morphplan
