#pragma once
// The repair step of the plan pipeline's retry (plan_pipeline.cpp, AttemptLoop): after a
// verification failure with a collision at t*, the next attempt must change the problem where
// the contact happened, not only scale weights (which re-converges to the same contact). The
// repair pins the trajectory to the front-end path there: the point of the front-end polyline
// nearest the contact, collision-free for the exact FCL check at the radius the attempt will
// fly there, becomes a hard interior waypoint (TrajectoryOptimizer::withPins).
// When the front-end path itself collides with the exact body (frontEndPathContact), the sampled
// body model missed the obstacle: the repair then refines the model (withRefinedBodyModel, cap
// rings on the flat faces) and the pipeline plans again from the front-end on.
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

/** Poses of the front-end path as flown: cubic Hermite between waypoints when every waypoint has
 *  a velocity and the times increase (which reproduces the A*'s primitives and shots exactly),
 *  straight lines otherwise; level attitude, the radius the attempt flies there (clamped to the
 *  mode's range); every waypoint plus points at most `stepM` apart in between. */
std::vector<BodyPose> frontEndPathPoses(const PlanningProblem& problem, const FrontEndResult& frontEnd,
                                        double stepM = 0.02);

/** The first point of the front-end path (frontEndPathPoses) the exact FCL checker finds in
 *  collision; nullopt when the whole path is free. A colliding front-end path means the planners'
 *  sampled body model (problem.collision.clearance) missed an obstacle that the exact body
 *  touches: pins taken from that path cannot repair the contact. */
std::optional<Eigen::Vector3d> frontEndPathContact(const PlanningProblem& problem,
                                                   const FrontEndResult& frontEnd, double stepM = 0.02);

/** `problem` with a denser sampled body model: the same field, checker and shape, with
 *  `capRings` sample rings on each flat face of the cylinder (BodySampling::capRings), so an
 *  obstacle poking into a face between the side rings is seen by the front-end and the
 *  optimizer. The problem is unchanged when its sampling has that many cap rings already. */
PlanningProblem withRefinedBodyModel(const PlanningProblem& problem, int capRings);

/** Adds `pin` to `pins` unless one within `minSpacing` (m) is there already; true if added. */
bool addPin(std::vector<PathPin>& pins, const PathPin& pin, double minSpacing = 0.05);

}  // namespace morphplan
