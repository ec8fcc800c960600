#pragma once
// Parameters of the kinodynamic A* (kinodynamic_astar.h), read from a pipeline's frontend.params.
#include "core/params.h"

namespace morphplan {

/** Parameters (pipeline keys in brackets). */
struct KinodynamicAStarConfig {
  /** Primitive duration range and number of levels [min_tau, max_tau, tau_levels]; one level = max_tau. */
  double minTau = 0.2, maxTau = 0.6;
  int tauLevels = 1;
  /** Longest duration of the first expansion from the start [init_max_tau]. */
  double initMaxTau = 0.8;
  /** Levels per axis of the acceleration in [-a_max, a_max] [acc_levels] (combinations beyond
   *  ||a|| <= a_max are dropped) and of the radius acceleration in [-alpha_max, alpha_max]
   *  [radius_acc_levels]. */
  int accLevels = 5, radiusAccLevels = 1;
  /** Radius "target" controls [radius_levels]: besides the fixed levels, each expansion tries the
   *  radius accelerations that end the primitive at each of this many radii spread over the
   *  mode's range, and the one that stops the radius rate; all within alpha_max. The range is
   *  only 8 cm, so fixed acceleration levels alone overshoot it in one 0.6 s primitive. */
  int radiusLevels = 3;
  /** Weights: time w_T [w_time], radius regularisation a [radius_weight], heuristic [lambda_heu]. */
  double wTime = 10.0, radiusWeight = 20.0, lambdaHeu = 5.0;
  /** Closed-set cell size in position [resolution_m] and radius [radius_resolution_m]. */
  double resolution = 0.1, radiusResolution = 0.04;
  /** Minimum uniform clearance checks per primitive, ends included [check_num] (the conservative
   *  sweep adds checks where the clearance is small, so 2 suffices; Fast-Planner uses 5). */
  int checkNum = 2;
  /** Check a primitive only when its end node is expanded [lazy_collision]: far fewer sweeps,
   *  since most children are never expanded; the result is the same path search over valid
   *  primitives (an invalid node is dropped on expansion and its cell freed). */
  bool lazyCollision = true;
  /** Node pool size [max_nodes]. */
  int maxNodes = 100000;
  /** A shot to the goal is tried from nodes closer than this [shot_distance_m]. */
  double shotDistance = 3.0;
  /** Waypoint spacing along the shot, s [output_dt]. */
  double outputDt = 0.1;
  /** Obstacle-aware heuristic [guide_heuristic]: the OBVP's duration bound uses the distance-to-go
   *  of a coarse grid Dijkstra from the goal (GuideDistanceField) instead of the straight line
   *  alone. Grid cell size [guide_resolution_m] and the clearance tolerance [guide_tolerance_m]: a
   *  cell is open when its clearance estimate (centre, or the best field voxel in it near the
   *  threshold) is at least lower radius + margin - tolerance. The default 0.05 m (half a field
   *  voxel) opens 0.40 m gaps for r_min and keeps them closed for r_max. In adaptive mode the
   *  steps are weighted by the radius penalty the A* would pay there [guide_radius_penalty]. */
  bool guideHeuristic = true;
  double guideResolution = 0.2, guideTolerance = 0.05;
  bool guideRadiusPenalty = true;
  /** The guide is only built when a plain-OBVP search has expanded this many nodes in a row
   *  without getting 0.5 m closer to the goal [guide_after_expansions] (it is stuck in front of
   *  an obstacle); the search then restarts with the guide (0: guide from the start). Keeps
   *  easy queries (open fields) free of the precomputation. */
  int guideAfterExpansions = 30;
  /** The same for the fixed-size modes [guide_after_expansions_fixed_size]: without passages
   *  the guide only sharpens the heuristic, and dense pillar fields stall a plain search for a
   *  while without needing it. */
  int guideAfterExpansionsFixedSize = 400;
  /** Rounds of the guide's repair [guide_repairs] (adaptive mode): a tight stretch of the guide's route that
   * no straight body of radius >= the lower radius traverses (narrow_passage.h, `blocked`) is closed in the
   * guide and the route computed again, at most this many times (0: off). */
  int guideRepairs = 4;
  /** The repaired guide is used only after the search with the guide as built has expanded this
   *  many nodes in a row without getting 0.5 m closer to the goal [guide_repair_after_expansions]
   *  (0: never); the search then starts again with the repaired guide. */
  int guideRepairAfterExpansions = 500;
  /** Narrow-passage subgoals [passages] (with the guide): stretches of the guide path the
   *  full-size body does not fit (fixed-size modes: where the body fits with less than 5 cm to
   *  spare) become straight centred passages (narrow_passage.h);
   *  popped nodes within [passage_shot_distance_m] of a passage entry ahead try an analytic shot
   *  to the entry (OBVP with the passage velocity, checked for collision and every limit)
   *  followed by the straight constant-radius, constant-velocity segment to the exit, added as
   *  one child. Passage speed = [passage_speed_fraction] x v_max; at most [passage_attempts]
   *  shots per passage. */
  bool passages = true;
  double passageShotDistance = 3.0, passageSpeedFraction = 0.5;
  int passageAttempts = 40;

  /** Reads the keys above from params (unknown keys are left to the registry). */
  static KinodynamicAStarConfig fromParams(const Params& params);
};

}  // namespace morphplan
