#pragma once
// The repair step of the plan pipeline's retry (plan_pipeline.cpp, AttemptLoop): after a
// verification failure with a collision at t*, the next attempt must change the problem where
// the contact happened, not only scale weights (which re-converges to the same contact). The
// repair pins the trajectory to the front-end path there: the point of the front-end polyline
// nearest the contact, collision-free for the exact FCL check at the radius the attempt will
// fly there, becomes a hard interior waypoint (TrajectoryOptimizer::withPins).
#include <optional>
#include <vector>

#include "core/frontend_result.h"
#include "pipeline/trajectory_verifier.h"
#include "plugins/api/optimizer.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** The pin for a collision reported by `failure` (failedCheck "collision" or
 *  "payload_collision"): the point of the front-end path nearest failure.position, with the
 *  front-end's radius there (adaptive) or the held radius. If that point collides (FCL, level
 *  attitude), the nearest front-end waypoint that does not; nullopt when none qualifies, when
 *  the failure is no collision, or when the path has fewer than two waypoints. */
std::optional<PathPin> pinForCollision(const PlanningProblem& problem, const FrontEndResult& frontEnd,
                                       const VerificationResult& failure);

/** Adds `pin` to `pins` unless one within `minSpacing` (m) is there already; true if added. */
bool addPin(std::vector<PathPin>& pins, const PathPin& pin, double minSpacing = 0.05);

}  // namespace morphplan
