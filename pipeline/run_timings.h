#pragma once
// The stage timings of one plan run, gathered from where each stage records its own wall time.
#include "core/plan_record.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Stage timings of a run on `problem` that produced `record`: read and octree from the scene's
 *  load times, field and FCL tree from the collision models' build times, reachability,
 *  front-end, optimizer and verification from the record. Write is 0; total is the sum of the setup stages
 * and the run's wall time (a command that also writes files sets both itself). */
StageTimings runTimings(const PlanningProblem& problem, const PlanRecord& record);

}  // namespace morphplan
