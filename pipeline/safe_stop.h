#pragma once
// The verified safe stop of the flight loop (issue 16): from a state in flight, a braking
// trajectory to rest that joins the state with continuity (p, v, a, j, r, r'), stays within the
// dynamic limits (exact polynomial extrema, plugins/optimizers/limit_guard.h) and shrinks towards
// r_min while braking when that gains clearance; a success only after the exact verifier
// (trajectory_verifier.h) passes it against the problem's collision models. No detours: when
// the straight brake collides the result is refused (verified = false, with the reason) and the
// loop falls back. Docs: docs/OPTIMIZER.md, "Stitched starts".
#include <string>

#include "core/trajectory.h"
#include "pipeline/stitching.h"
#include "pipeline/trajectory_verifier.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Outcome of planSafeStop. */
struct SafeStopResult {
  /** The trajectory passed the exact verifier (and the limits). */
  bool verified = false;
  /** The braking trajectory (also when refused, for diagnostics; empty when none was found). */
  PiecewiseTrajectory trajectory;
  /** Empty when verified; else why not (the verifier's message, or the limits). */
  std::string reason;
  /** Where the trajectory comes to rest, and the radius there, m. */
  Eigen::Vector3d restPosition = Eigen::Vector3d::Zero();
  double restRadius = 0.0;
};

/** Settings of the safe stop (the defaults are the loop's). */
struct SafeStopOptions {
  /** Shortest and longest braking time tried, s (a geometric grid in between). */
  double minDurationS = 0.1, maxDurationS = 30.0;
  /** Growth factor of the braking-time grid. */
  double durationGrowth = 1.15;
  /** The verification (sampling, tolerances). The braking profile is first sought within the
   *  limits exactly; only if none exists (a start at a limit whose jerk points outward) within
   *  the verifier's dynamicTolerance. */
  VerificationOptions verification;
};

/** A braking trajectory from `start` to rest (v = a = j = 0, rDot = 0) within the limits,
 *  shrinking towards r_min when that gains clearance, FCL-verified against `problem`'s
 *  collision models (pass the known map's pessimistic models). Positions: two quintic pieces
 *  with snap continuity between them, the shortest braking time on the grid whose exact extrema
 *  are within the limits. Radius: its rate braked to rest on its own (shorter) time scale, then
 *  (adaptive mode) a rest-to-rest shrink to r_min, kept when its sampled clearance is no worse. */
SafeStopResult planSafeStop(const PlanningProblem& problem, const StitchState& start);
/** As above with explicit settings. */
SafeStopResult planSafeStop(const PlanningProblem& problem, const StitchState& start,
                            const SafeStopOptions& options);

}  // namespace morphplan
