#pragma once
// Rotor thrusts for a wrench (collective thrust, body moments) within the rotor limits. The
// yaw moment comes from rotor drag (k_c / k_t ~ 0.015 m), so its authority is an order of
// magnitude below roll and pitch: inverting the allocation and clamping each rotor turns an
// infeasible yaw demand into rotors pinned pairwise at the limits, whose roll and pitch moments
// cancel, and the attitude is lost (issue 16, the seed-2 max_size collision: a yaw demand of
// 0.65 N m against ~0.24 available while braking with a turning heading). So yaw yields first,
// then roll and pitch (scaled together, keeping their direction), and the collective thrust last.
#include <Eigen/Core>

namespace morphplan {

/** Thrusts t with H t as near `wrench` = (f, Mx, My, Mz) as the limits [lo, hi] allow, in that
 *  priority: f and (Mx, My) exact and Mz scaled toward 0 when that suffices; else Mz = 0 and
 *  (Mx, My) scaled toward 0; then a per-rotor clamp. H is the 4x4 allocation (wrench = H t). */
Eigen::Vector4d allocateThrusts(const Eigen::Matrix4d& H, const Eigen::Vector4d& wrench, double lo,
                                double hi);

}  // namespace morphplan
