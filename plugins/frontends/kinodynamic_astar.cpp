#include "plugins/frontends/kinodynamic_astar.h"

#include <algorithm>
#include <chrono>

#include "core/errors.h"
#include "plugins/frontends/astar_search.h"

namespace morphplan {

using Clock = std::chrono::steady_clock;

KinodynamicAStar::KinodynamicAStar(KinodynamicAStarConfig config, std::string name)
    : config_(config), name_(std::move(name)) {}

FrontEndResult KinodynamicAStar::plan(const PlanningProblem& problem) {
  if (!problem.collision.clearance || !problem.scene || !problem.robot)
    throw InputError(name_, "the planning problem has no collision models, scene or robot");
  const auto t0 = Clock::now();
  FrontEndResult res;
  const bool fixedSize = problem.upperRadius() - problem.lowerRadius() < 1e-9;
  const int stall = fixedSize ? config_.guideAfterExpansionsFixedSize : config_.guideAfterExpansions;
  const bool staged = config_.guideHeuristic && stall > 0;
  if (staged) {
    // Stage 1: the plain OBVP heuristic until it stalls; easy queries (open fields) never pay
    // for the guide field. Stage 2 (only if it stalled): a fresh search with the guide.
    AStarSearch plain(config_, problem, false, static_cast<std::size_t>(stall), problem.timeBudgetS);
    res = plain.run();
    if (!plain.capped()) {
      res.frontend = name_;
      return res;
    }
  }
  std::size_t before = res.stats.expandedNodes;
  auto left = [&] {
    return std::max(0.0, problem.timeBudgetS - std::chrono::duration<double>(Clock::now() - t0).count());
  };
  // Stage 2 routes with the guide as built. If it stalls (a gap the guide's coarse openness
  // admits but no body passes makes the search flood in front of it), stage 3 starts again with
  // the guide repaired: such stretches closed and the route computed again. Searches that do
  // not stall that long, or whose guide has no such stretch, never pay for the repair.
  // Adaptive mode only: a held radius meets gaps that are closed for it by design (max_size takes
  // the open ends), and its searches are left as they were.
  const bool repair = !fixedSize && config_.guideHeuristic && config_.passages && config_.guideRepairs > 0 &&
                      config_.guideRepairAfterExpansions > 0;
  KinodynamicAStarConfig asBuilt = config_;
  asBuilt.guideRepairs = 0;
  AStarSearch search(asBuilt, problem, true,
                     repair ? static_cast<std::size_t>(config_.guideRepairAfterExpansions) : 0, left());
  if (repair) search.capOnlyIfRepairable();
  res = search.run();
  if (repair && search.capped()) {
    before += res.stats.expandedNodes;
    AStarSearch repaired(config_, problem, true, 0, left());
    res = repaired.run();
  }
  res.stats.expandedNodes += before;
  res.stats.wallTimeS = std::chrono::duration<double>(Clock::now() - t0).count();
  res.frontend = name_;
  return res;
}

}  // namespace morphplan
