#include "plugins/frontends/astar_node_pool.h"

#include <algorithm>

namespace morphplan {

AStarNodePool::AStarNodePool(std::size_t capacity) : capacity_(capacity) {
  nodes_.reserve(std::min<std::size_t>(capacity, 1 << 16));
  index_.reserve(std::min<std::size_t>(capacity, 1 << 16));
}

int AStarNodePool::add(const AStarNode& node) {
  if (nodes_.size() >= capacity_) return -1;
  nodes_.push_back(node);
  const int i = static_cast<int>(nodes_.size() - 1);
  index_[node.key] = i;
  return i;
}

int AStarNodePool::find(std::uint64_t key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? -1 : it->second;
}

void AStarNodePool::forget(std::uint64_t key, int index) {
  const auto it = index_.find(key);
  if (it != index_.end() && it->second == index) index_.erase(it);
}

void AStarNodePool::pushOpen(int index) {
  open_.push({nodes_[static_cast<std::size_t>(index)].f, index});
}

int AStarNodePool::popOpen() {
  while (!open_.empty()) {
    const Entry e = open_.top();
    open_.pop();
    const AStarNode& n = nodes_[static_cast<std::size_t>(e.index)];
    if (n.closed || e.f != n.f) continue;  // stale: closed already or improved since pushed
    return e.index;
  }
  return -1;
}

}  // namespace morphplan
