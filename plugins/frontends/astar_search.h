#pragma once
// One search of the kinodynamic A* (kinodynamic_astar.h): a hybrid A* over X = [p, r, v, v_r]
// expanding constant-acceleration primitives in x, y, z and r, pruned by the dynamic limits, the
// radius range of the mode and the full-shape clearance (astar_motion_checker.h), ordered by the
// OBVP heuristic (optionally bounded by the guide field's distance to go), with shots to the goal
// and to narrow-passage entries from popped nodes (astar_shots.h) and the path built from the
// node chain (astar_path_builder.h).
#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "core/frontend_result.h"
#include "plugins/api/planning_problem.h"
#include "plugins/frontends/astar_motion_checker.h"
#include "plugins/frontends/astar_node_pool.h"
#include "plugins/frontends/astar_shots.h"
#include "plugins/frontends/astar_time_checker.h"
#include "plugins/frontends/guide_distance_field.h"
#include "plugins/frontends/kinodynamic_astar_config.h"
#include "plugins/frontends/narrow_passage.h"

namespace morphplan {

/** One search over one problem (construct, run once). */
class AStarSearch {
 public:
  /** @param cfg, pb the configuration and the query (both outlive the search);
   *  @param useGuide build the guide field (when the config enables it); @param maxExpansions
   *  stop with `capped()` after this many expansions (0: no cap); @param budget wall clock, s. */
  AStarSearch(const KinodynamicAStarConfig& cfg, const PlanningProblem& pb, bool useGuide,
              std::size_t maxExpansions, double budget);

  /** Runs the search once: the result with its status, waypoints and statistics. */
  FrontEndResult run();

  /** True when run() stopped at the expansion cap. */
  bool capped() const { return capped_; }
  /** Keep the expansion cap only when the guide, once built, has a stretch its repair would close
   *  (findNarrowPassages' `blocked`); otherwise search on uncapped. Call before run(). */
  void capOnlyIfRepairable() { capOnlyIfRepairable_ = true; }

 private:
  // The result so far with its status, message, expansions and wall time.
  FrontEndResult finish(PlanStatus status, const std::string& message);

  // The control lattice: accelerations within a_max on a grid per axis, radius acceleration
  // levels, and the primitive durations (longer ones from the start).
  void buildLattice();

  // The goal state: the goal radius clamped to the mode's range; in adaptive mode, when that
  // violates the margin, the largest radius below it (5 mm steps) that keeps it.
  bool resolveGoal();

  // The guide field from the goal (its steps weighted by the radius penalty in adaptive mode)
  // and, when it reaches the start, the narrow passages along its path.
  void buildGuide(const Eigen::Vector4d& start);

  // Stall detection (deterministic: counts expansions, not time).
  bool stalled(double toGoal);

  double clearanceOf(int node) const { return clearance_[static_cast<std::size_t>(node)]; }

  // Lazy collision checking: the primitive into a popped node is swept now; an invalid node is
  // dropped and its cell freed. False when it was invalid.
  bool checkedOnExpansion(int cur);

  // Heuristic: the OBVP to the goal, its duration bounded below by the speed bounds and by the
  // obstacle-aware distance to go d (no motion covers d faster than d / v_max).
  double heuristic(const Eigen::Vector4d& p, const Eigen::Vector4d& v) const;

  // Closed-set cell of a state: 16 bits per position axis and for the radius bin; with moving
  // obstacles 13 bits per position axis, 8 for the radius bin and 17 for the scene-time bin
  // (kTimeBinS) where a moving obstacle is near (AStarTimeChecker::threatened; elsewhere the
  // top bin), so a later visit of a threatened cell (a wait) is a new state.
  std::uint64_t keyOf(const Eigen::Vector4d& p, double time) const;

  // Radius accelerations to try from node n over tau: the fixed levels, the ones landing on
  // each target radius, and the one stopping the radius rate (deduplicated, within alpha_max).
  void radiusControls(const AStarNode& n, double tau, std::vector<double>& out) const;

  // True when r(t) = r0 + vr0 t + ar t^2 / 2 stays in the mode's range over [0, tau].
  bool radiusInRange(double r0, double vr0, double ar, double tau) const;

  // Puts `node` in its cell: replaces the open node `existing` (>= 0) or adds a new one.
  // False when the pool is full.
  bool place(int existing, const AStarNode& node, double endClr);

  // The children of node `cur` over every duration, radius control and acceleration.
  // False when the pool is full.
  bool expand(int cur);

  // The child of `node` (index cur) under control u over tau: kept when within the limits and
  // the radius range, in a new cell or cheaper than its cell's open node, and (lazily: its end
  // state; otherwise the whole primitive) collision-free. False only when the pool is full.
  bool tryPrimitive(int cur, const AStarNode& node, const Eigen::Vector4d& u, double tau);

  // The narrow passages along the guide path whose straight segment is free (it does not
  // depend on the node, so it is checked once here).
  void findPassages(const Eigen::Vector4d& start, std::vector<Eigen::Vector3d>* blocked = nullptr);

  // Shots from a popped node to the entries of the passages just ahead of it; each success adds
  // the passage exit as a child. False when the pool is full.
  bool tryPassages(int cur);

  bool buildGuide_ = false;
  std::size_t maxExpansions_ = 0;
  double budget_ = 1.0;
  bool capped_ = false, capOnlyIfRepairable_ = false;
  const KinodynamicAStarConfig& cfg_;
  const PlanningProblem& pb_;
  AStarMotionChecker checker_;
  AStarShots shots_;
  AStarTimeChecker timed_;
  AStarNodePool pool_;
  std::vector<double> clearance_;  // clearance of each node's state, parallel to the pool
  double rLo_ = 0.0, rHi_ = 0.0, rMax_ = 0.0;
  Bounds bounds_;
  std::vector<Eigen::Vector3d> controls_;
  std::vector<double> radiusAccLevels_, radiusCtl_;
  bool fixedRadius_ = false;
  std::vector<double> taus_, initTaus_;
  Eigen::Vector4d goal_ = Eigen::Vector4d::Zero();
  std::size_t expanded_ = 0;
  GuideDistanceField guide_;
  bool useGuide_ = false;
  std::vector<NarrowPassage> passages_;
  std::vector<int> attempts_;
  std::vector<PassageEdge> passageEdges_;
  double bestDistance_ = 0.0;
  std::size_t sinceProgress_ = 0;
  std::chrono::steady_clock::time_point t0_;
  FrontEndResult result_;
};

}  // namespace morphplan
