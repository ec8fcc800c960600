#pragma once
// The pipeline's step before any front-end: the free-space connectivity check of
// collision/reachability.h at r_min and, in a mode that holds the radius above r_min
// (max_size, fixed), at the mode's radius too. A query it proves unreachable ends as
// `unreachable` without a search.
#include <string>

#include "collision/reachability.h"
#include "core/plan_record.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Outcome of the pre-check. */
struct ReachabilityPrecheck {
  /** False when the query is proven unreachable (at r_min, or at the mode's radius). */
  bool reachable = true;
  /** Why not: which of start and goal is enclosed, and whether shrinking would connect them. */
  std::string message;
  /** Wall time of both checks, s. */
  double wallTimeS = 0.0;
};

/** Runs the check(s) for `problem`. `radiusTolerance` (m) is how far below its mode's range the
 *  verifier lets the radius go (VerificationOptions::radiusTolerance): the checked body is that
 *  much smaller. Without a distance field (or scene) it says reachable. */
ReachabilityPrecheck runReachabilityPrecheck(const PlanningProblem& problem, double radiusTolerance);

/** The check at radius `radius` (m) for `problem`'s body, field and bounds. */
ReachabilityResult checkProblemReachability(const PlanningProblem& problem, double radius);

}  // namespace morphplan
