#pragma once
// Small pieces shared by the front-ends: OMPL seeding, the goal radius, the run's clock and
// result, OMPL termination conditions and planner parameters, kinodynamic waypoints.
#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <Eigen/Core>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/frontend_result.h"
#include "core/params.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Re-seeds OMPL's seed generator so that every RNG created afterwards (space information,
 *  samplers, planner, simplifier) is reproducible. OMPL 1.5 re-seeds even after the first RNG
 *  exists but logs an error then; that message is silenced here. Seed 0 maps to 1 (OMPL reads
 *  0 as "random"). Also lowers OMPL's log level to errors. */
void seedOmpl(std::uint64_t seed);

/** The goal radius to plan for: the problem's goal radius clamped to the mode's range; in
 *  adaptive mode, when that is not free (`freeAt` false), the largest free radius below it in
 *  5 mm steps; nullopt when none is free. */
std::optional<double> resolveGoalRadius(const PlanningProblem& problem,
                                        const std::function<bool(double radius)>& freeAt);

/** True when the problem's scene has moving obstacles (which a front-end that knows no time
 *  must refuse with PlanStatus::DynamicUnsupported). */
bool hasMovingObstacles(const PlanningProblem& problem);

/** One front-end run: checks that the problem has its models (InputError naming the front-end
 *  otherwise), starts the clock, and fills the result's status, message and wall time. */
class FrontEndRun {
 public:
  FrontEndRun(const PlanningProblem& problem, const std::string& frontEndName);
  /** Seconds since construction. */
  double elapsed() const;
  /** What is left of the problem's time budget, s (at least 1 ms). */
  double remainingBudget() const;
  /** True once at least 95 % of the budget has passed (a search that stopped then ran out of time). */
  bool outOfTime() const;
  FrontEndResult& result() { return result_; }
  /** Sets status, message and wall time; returns the result. */
  FrontEndResult finish(PlanStatus status, const std::string& message);
  /** A search that ended without a path: Timeout when outOfTime(), NoPath otherwise. */
  FrontEndResult fail(const std::string& message) {
    return finish(outOfTime() ? PlanStatus::Timeout : PlanStatus::NoPath, message);
  }

 private:
  std::chrono::steady_clock::time_point t0_;
  double budgetS_;
  FrontEndResult result_;
};

/** Ends an OMPL solve after `seconds`, or (limit > 0) once `count() >= limit`: a work budget that
 *  makes anytime planners stop at the same point in every run. */
ompl::base::PlannerTerminationCondition budgetTermination(double seconds, std::function<std::size_t()> count,
                                                          std::size_t limit);

/** The planner parameters among `params`: every key not in `ownKeys` must be a parameter of the
 *  OMPL planner whose ParamSet is `probe` (set on it to validate the value); InputError naming
 *  the key otherwise, with the valid names. Returns key -> value text. */
std::map<std::string, std::string> readOmplPlannerParams(const Params& params,
                                                         const std::set<std::string>& ownKeys,
                                                         ompl::base::ParamSet& probe,
                                                         const std::string& plannerName);

/** A waypoint of a kinodynamic path: position p.head<3>(), radius p[3], and their rates v. */
Waypoint kinodynamicWaypoint(double t, const Eigen::Vector4d& p, const Eigen::Vector4d& v);

}  // namespace morphplan
