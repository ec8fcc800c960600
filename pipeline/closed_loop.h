#pragma once
// Closed-loop run of one controller on the simulator along a reference trajectory: the
// controller at its own rate (100 Hz), the simulator at 1 kHz, the servo tracking r(t).
// Used by `morphplan track`, `morphplan bench figure8` and the tests; its log is written as the
// track CSV by track_csv.h.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "plugins/api/controller.h"
#include "sim/disturbances.h"

namespace morphplan {

/** Options of a closed-loop run. */
struct ClosedLoopOptions {
  double simDt = 0.001;
  std::uint64_t seed = 1;
  /** Position error beyond which the run counts as diverged, m. */
  double divergenceBound = 1.0;
  /** Yaw of the reference attitude, rad. */
  double yaw = 0.0;
  /** Simulated time, s; 0 = the reference's duration. A reference longer than the run keeps
   *  the NMPC horizon from seeing an artificial stop at the end of a periodic path. */
  double duration = 0.0;
};

/** One logged control step. */
struct TrackRow {
  double t = 0.0;
  Eigen::Vector3d pRef, p, vRef, v;
  Eigen::Quaterniond qRef, q;
  double rRef = 0.0, r = 0.0;
  Eigen::Vector4d thrusts;
  Eigen::Vector3d forceEstimate;
  /** True disturbance force (drag + wind) at that step, N. */
  Eigen::Vector3d forceTrue;
};

/** Result of a run. */
struct ClosedLoopResult {
  std::vector<TrackRow> rows;
  /** RMS and maximum of the position error over the control steps, m. */
  double rmse = 0.0, maxError = 0.0;
  bool diverged = false;
  /** Why it diverged (empty otherwise). */
  std::string divergence;
  double simulatedSeconds = 0.0, wallSeconds = 0.0;
  /** Processor time of this process during the run, s (wall time suffers on a shared machine). */
  double cpuSeconds = 0.0;
};

/** Runs `controller` (already built) from the reference's initial state to its end. */
ClosedLoopResult runClosedLoop(RobotModelPtr robot, Controller& controller,
                               const PiecewiseTrajectory& reference, const DisturbanceSettings& disturbances,
                               const ClosedLoopOptions& options);

}  // namespace morphplan
