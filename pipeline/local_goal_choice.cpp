#include "pipeline/local_goal_choice.h"

#include <algorithm>
#include <functional>
#include <utility>

namespace morphplan {
namespace {

using FitTest = std::function<bool(const Eigen::Vector3d&, double)>;

/** The body at (p, r) keeps clearance m in the known map and is free by the exact FCL check. */
FitTest fitsWith(const KnownMap& map, double m) {
  return [&map, m](const Eigen::Vector3d& p, double r) {
    return map.clearance()->clearance(p, r) >= m &&
           !map.checker()->inCollision({p, r, Eigen::Matrix3d::Identity()});
  };
}

// No point of the guide fits (the robot is too near a wall, or the guide starts in unseen
// space): the nearest known-free point within 1 m where the body fits at r_min, to back off
// to. Candidates are tried nearest first, so the costly fit test runs only until the answer
// (deterministic: lattice order breaks ties, the sort is stable).
std::optional<LocalGoal> backOff(const Eigen::Vector3d& from, double step, double rLow,
                                 const std::function<bool(const Eigen::Vector3d&)>& knownFree,
                                 const FitTest& fits) {
  const int k = static_cast<int>(std::lround(1.0 / step));
  std::vector<std::pair<double, Eigen::Vector3d>> candidates;
  for (int dx = -k; dx <= k; ++dx)
    for (int dy = -k; dy <= k; ++dy)
      for (int dz = -k; dz <= k; ++dz) {
        const Eigen::Vector3d p = from + step * Eigen::Vector3d(dx, dy, dz);
        const double d = (p - from).norm();
        if (d >= 0.1 && d <= 1.0) candidates.emplace_back(d, p);
      }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [d, p] : candidates)
    if (knownFree(p) && fits(p, rLow)) return LocalGoal{p, rLow, false};
  return std::nullopt;
}

}  // namespace

std::optional<LocalGoal> chooseLocalGoal(const std::vector<Eigen::Vector3d>& guidePath,
                                         const Eigen::Vector3d& from, const KnownMap& map,
                                         const LocalGoalSettings& s) {
  auto knownFree = [&map](const Eigen::Vector3d& p) { return map.knowledge(p) == VoxelKnowledge::Free; };
  std::optional<LocalGoal> local =
      pickLocalGoal(guidePath, s.horizonM, s.rLow, s.rHigh, knownFree, fitsWith(map, s.margin + s.standoffM));
  if (!local || (local->position - from).norm() < 0.05) {  // no progress with it: the margin alone
    const auto plain =
        pickLocalGoal(guidePath, s.horizonM, s.rLow, s.rHigh, knownFree, fitsWith(map, s.margin));
    if (plain) local = plain;
  }
  if (!local) local = backOff(from, s.stepM, s.rLow, knownFree, fitsWith(map, s.margin + s.standoffM));
  return local;
}

}  // namespace morphplan
