#pragma once
// Radius waypoints moved back inside their range when the solved radius leaves it by more than
// the limit guard's affine map may remove (limit_guard.h moves a boundary radius by at most
// 1 mm): the soft safety term can push the radius far outside (rim points expanding away from an
// obstacle over or under the ring), and a quintic through a waypoint at r_max can bulge past it.
// Only radius variables change; the MINCO radius column is re-solved for the same durations and
// positions, so the trajectory stays C^4 and its path is the same.
#include "plugins/optimizers/minco_objective.h"

namespace morphplan {

/** What reshapeRadius did. */
struct RadiusReshape {
  /** Waypoint moves made (clamps and corrections), rounds run. */
  int moves = 0, rounds = 0;
};

/** On the solution x of `objective` (radius free): clamps every radius waypoint into [lo, hi]
 *  (the inset range), then up to `maxRounds` times moves the waypoints at both ends of each piece
 *  whose exact radius extremum leaves [lo, hi] back by that excess (clamped into [lo, hi]), and
 *  re-solves. Stops when every piece's radius is inside [lo, hi] or nothing moves. */
RadiusReshape reshapeRadius(MincoObjective& objective, double* x, double lo, double hi, int maxRounds = 8);

}  // namespace morphplan
