#pragma once
// One receding-horizon replan of the flight loop: a PlanningProblem on the known map's
// PESSIMISTIC models (unknown = occupied, so every committed segment lies in known free
// space) from the stitched state at the commit time to a local goal at rest, the configured
// pipeline (front-end -> optimizer -> exact FCL verification against the known map), and the
// verified safe stop that branches off the new trajectory one replan period later.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "collision/known_map.h"
#include "core/trajectory.h"
#include "pipeline/pipeline_config.h"
#include "pipeline/safe_stop.h"
#include "pipeline/stitching.h"
#include "plugins/api/planning_problem.h"
#include "plugins/api/registry.h"

namespace morphplan {

/** What one replan produced. */
struct ReplanResult {
  /** True when a trajectory verified (and arrived within the deadline, when one is set). */
  bool success = false;
  /** Plan status name ("success", "no_path", ..., or "late" / "no_local_goal"). */
  std::string status;
  /** The verified trajectory; its time 0 is the commit time. */
  PiecewiseTrajectory trajectory;
  /** The stop branching off `trajectory` at the next commit time (verified or not, see its flag). */
  SafeStopResult safeStop;
  /** Wall time of the plan (front-end + optimizer + verification), s. */
  double latencyS = 0.0;
};

/** Builds and runs replans for one flight. */
class Replanner {
 public:
  /** @param deadlineS wall-time bound on a plan, s; a later plan counts as no plan (0: only the
   *  pipeline's own budgets apply, which keeps the loop deterministic). */
  Replanner(RobotModelPtr robot, PipelineConfig pipeline, const PluginRegistry& registry, double periodS,
            double deadlineS = 0.0);

  /** The problem on the map's pessimistic models from `start` to (goal, goalRadius) at rest. */
  PlanningProblem makeProblem(const KnownMap& map, const StitchState& start, const Eigen::Vector3d& goal,
                              double goalRadius, std::uint64_t seed) const;
  /** Plans from `start` (the stitched state at the commit time) to the local goal. */
  ReplanResult plan(const KnownMap& map, const StitchState& start, const Eigen::Vector3d& goal,
                    double goalRadius, std::uint64_t seed) const;
  /** A verified stop from `start` on the current map (the fallback when no plan arrives). */
  SafeStopResult stopFrom(const KnownMap& map, const StitchState& start) const;
  /** The pipeline's radius bounds in force ([r_min, r_max] for adaptive, one value otherwise). */
  double lowerRadius() const { return lowerRadius_; }
  double upperRadius() const { return upperRadius_; }
  const PipelineConfig& pipeline() const { return pipeline_; }
  /** The moving obstacles every later problem plans against (issue 17: the tracker's
   *  predictions or the true motion, pipeline/sensed_obstacles.h); empty: none. */
  void setMovingObstacles(std::vector<DynamicObstacle> obstacles) { moving_ = std::move(obstacles); }

 private:
  RobotModelPtr robot_;
  PipelineConfig pipeline_;
  const PluginRegistry& registry_;
  double periodS_, deadlineS_;
  double lowerRadius_ = 0.0, upperRadius_ = 0.0;
  std::vector<DynamicObstacle> moving_;
};

}  // namespace morphplan
