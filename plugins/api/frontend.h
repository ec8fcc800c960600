#pragma once
// The front-end concept: a path search from start to goal in position and radius.
#include <memory>
#include <string>

#include "core/frontend_result.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** A registered front-end. Implementations honour problem.timeBudgetS and problem.seed. */
class FrontEnd {
 public:
  virtual ~FrontEnd() = default;
  /** Searches a path; never throws for "no path" (that is a status). */
  virtual FrontEndResult plan(const PlanningProblem& problem) = 0;
  /** True when plan() avoids the scene's moving obstacles at the times it flies past them
   *  (issue 17). A front-end that does not (the default, so a plugin written before moving
   *  obstacles is safe) is refused on such scenes with PlanStatus::DynamicUnsupported by the
   *  plan pipeline, and should return that status itself when called directly. */
  virtual bool handlesMovingObstacles() const { return false; }
};

/** Unique ownership of a front-end instance. */
using FrontEndPtr = std::unique_ptr<FrontEnd>;

}  // namespace morphplan
