#pragma once
// The optimizer's final gate on the limits the verifier checks (pipeline/verification_checks.h):
// the penalties are sampled K + 1 times per piece and are soft, so a trajectory can leave a
// limit between samples or sit a little outside it. The gate takes the exact extrema of r, |v|,
// |a|, |r'| and |r''| over every piece (polynomial_extrema.h, not samples: denser than any
// verification sampling) and moves the trajectory inside by two maps that keep it a C^2
// piecewise quintic and keep its path: an affine map of the radius column (toward the far side
// of its range, so the body only shrinks where it was too large) and a uniform time dilation
// (v / s, a / s^2, r' / s, r'' / s^2). Docs: docs/OPTIMIZER.md, "Limits between samples".
#include <string>

#include "core/trajectory.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** The exact extrema of the limited quantities of a trajectory over its whole duration. */
struct TrajectoryExtrema {
  double minRadius = 0.0, maxRadius = 0.0;
  /** max |v|, |a| (m/s, m/s^2), max |r'|, |r''| (m/s, m/s^2). */
  double maxSpeed = 0.0, maxAcc = 0.0, maxRadiusRate = 0.0, maxRadiusAcc = 0.0;
  /** Global times of the radius extrema, s. */
  double tMinRadius = 0.0, tMaxRadius = 0.0;
};

/** Extrema over all t in [0, T] (critical points of r, |v|^2, |a|^2, r', r'' per piece). */
TrajectoryExtrema trajectoryExtrema(const PiecewiseTrajectory& trajectory);

/** What the gate enforces. */
struct LimitGuardSettings {
  /** Radius range, m, and whether the radius is a variable (held radii are not touched). */
  double rMin = 0.131, rMax = 0.211;
  bool radiusFree = true;
  DynamicLimits limits;
  /** Relative tolerance on the dynamic limits: the gate holds every |v|, |a|, |r'|, |r''| at
   *  most L (1 + tolerance) (the optimizer passes the verifier's 5 %; 0 holds L itself). */
  double dynamicTolerance = 0.0;
  /** Largest change of the boundary radius the radius map may make, m (the map moves every
   *  radius by at most the overshoot it removes; beyond this the trajectory is left as is and
   *  verification reports it). */
  double maxBoundaryRadiusShift = 1e-3;
  /** The start state is held (a stitched replan): the radius map, which moves r(0) and scales
   *  r'(0), is not applied, and the time dilation only when the start is at rest (v, a, j and
   *  r' zero, which the dilation keeps). */
  bool holdStart = false;
};

/** What the gate did. */
struct LimitGuardReport {
  /** Extrema before and after. */
  TrajectoryExtrema before, after;
  /** Slope of the radius map (1: untouched) and the time dilation factor (1: untouched). */
  double radiusScale = 1.0, timeDilation = 1.0;
  /** Whether every limit holds exactly after the gate. */
  bool withinLimits = true;
  /** Empty, or why a map was not applied. */
  std::string note;
};

/** Moves `trajectory` inside the limits (see the file comment); never changes positions along
 *  the path or the end positions. The time dilation is skipped when the trajectory starts or
 *  ends moving (it would change those boundary velocities). */
LimitGuardReport enforceLimits(PiecewiseTrajectory& trajectory, const LimitGuardSettings& settings);

/** How far the guard's radius map would move the trajectory: the larger of the radius range's
 *  excess beyond [rMin, rMax] and the shift of either boundary radius, m (0 when inside). */
double radiusMapReach(const PiecewiseTrajectory& trajectory, const LimitGuardSettings& settings);

/** `trajectory` with every duration times s (> 0): sigma_new(t) = sigma(t / s). */
PiecewiseTrajectory dilateTime(const PiecewiseTrajectory& trajectory, double s);

}  // namespace morphplan
