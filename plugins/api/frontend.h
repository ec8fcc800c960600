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
};

/** Unique ownership of a front-end instance. */
using FrontEndPtr = std::unique_ptr<FrontEnd>;

}  // namespace morphplan
