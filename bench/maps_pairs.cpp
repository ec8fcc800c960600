#include "bench/maps_pairs.h"

#include <octomap/OcTree.h>

#include <optional>
#include <random>
#include <sstream>

#include "core/errors.h"

namespace morphplan {
namespace {

/** True when the map records free space at all (a sensor map) rather than occupied voxels only. */
bool recordsFreeSpace(const octomap::OcTree& tree) {
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (!tree.isNodeOccupied(*it)) return true;
  return false;
}

class PointTest {
 public:
  PointTest(const Scene& scene, const DistanceField& field, double clearance)
      : tree_(*scene.octree),
        field_(field),
        clearance_(clearance),
        knownFree_(recordsFreeSpace(*scene.octree)) {}

  bool free(const Eigen::Vector3d& p) const {
    if (field_.distance(p) < clearance_) return false;
    if (!knownFree_) return true;
    const octomap::OcTreeNode* node = tree_.search(p.x(), p.y(), p.z());
    return node && !tree_.isNodeOccupied(node);
  }

 private:
  const octomap::OcTree& tree_;
  const DistanceField& field_;
  double clearance_;
  bool knownFree_;
};

}  // namespace

std::vector<MapsBenchPair> sampleFreePairs(const Scene& scene, const DistanceField& field,
                                           const PairSampling& sampling, const std::string& where,
                                           std::size_t& draws) {
  const Eigen::Vector3d lo = scene.bounds.min.array() + sampling.clearanceM;
  const Eigen::Vector3d hi = scene.bounds.max.array() - sampling.clearanceM;
  if (!(hi.array() > lo.array()).all())
    throw InputError(where, "the bounds shrunk by the clearance " + shortestDecimal(sampling.clearanceM) +
                                " m leave no room for a start or goal");
  const PointTest test(scene, field, sampling.clearanceM);
  const std::size_t limit = 10000 + 200 * sampling.count;
  draws = 0;
  std::vector<MapsBenchPair> pairs;
  for (std::size_t i = 0; i < sampling.count && draws < limit; ++i) {
    std::seed_seq seq{static_cast<std::uint32_t>(sampling.seed),
                      static_cast<std::uint32_t>(sampling.seed >> 32), static_cast<std::uint32_t>(i)};
    std::mt19937_64 rng(seq);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto draw = [&]() -> std::optional<Eigen::Vector3d> {
      for (; draws < limit;) {
        ++draws;
        const Eigen::Vector3d p(lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()),
                                lo.z() + u(rng) * (hi.z() - lo.z()));
        if (test.free(p)) return p;
      }
      return std::nullopt;
    };
    const std::optional<Eigen::Vector3d> start = draw();
    std::optional<Eigen::Vector3d> goal;
    while (start && draws < limit) {
      goal = draw();
      if (!goal || (*goal - *start).norm() >= sampling.minDistanceM) break;
      goal.reset();
    }
    if (start && goal) pairs.push_back(MapsBenchPair{i, *start, *goal});
  }
  if (pairs.size() < sampling.count) {
    std::ostringstream os;
    os << "found only " << pairs.size() << " of " << sampling.count
       << " start/goal pairs with clearance >= " << shortestDecimal(sampling.clearanceM)
       << " m and distance >= " << shortestDecimal(sampling.minDistanceM) << " m in " << draws
       << " draws (lower --clearance or --min-distance)";
    throw InputError(where, os.str());
  }
  return pairs;
}

}  // namespace morphplan
