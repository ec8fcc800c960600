#pragma once
// Time stamps for a geometric (position, radius) path so that geometric front-ends hand the
// optimizer the same timed waypoints as the kinodynamic A*: each straight segment is flown
// rest-to-rest with a trapezoidal speed profile that respects v_max / a_max in position and
// omega_max / alpha_max in radius.
#include <Eigen/Core>
#include <vector>

#include "core/frontend_result.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** Duration of a rest-to-rest trapezoidal (or triangular) profile over `distance`. */
double trapezoidalDuration(double distance, double maxVel, double maxAcc);
/** Distance covered at time t of that profile (clamped to [0, distance]). */
double trapezoidalProgress(double t, double distance, double maxVel, double maxAcc);

/** Timed waypoints along the polyline `vertices` (x, y, z, r): rest at every vertex, extra
 *  waypoints where a segment is longer than maxSpacing (same line, times from the profile).
 *  hasVelocity is false (speeds between vertices are not part of the output). */
std::vector<Waypoint> allocateTimes(const std::vector<Eigen::Vector4d>& vertices, const DynamicLimits& limits,
                                    double maxSpacing = 1.0);

/** Position length of a waypoint polyline, m. */
double polylineLength(const std::vector<Waypoint>& waypoints);

}  // namespace morphplan
