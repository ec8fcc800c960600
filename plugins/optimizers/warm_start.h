#pragma once
// Turns any front-end result into the optimizer's initial guess: interior waypoints and piece
// durations at a chosen piece count, resampled in time along the front-end path.
#include <Eigen/Core>
#include <vector>

#include "core/frontend_result.h"
#include "plugins/api/optimizer.h"

namespace morphplan {

/** Initial MINCO parameters. */
struct WarmStart {
  /** Interior waypoints, 4 x (M - 1) (x, y, z, r). */
  Eigen::Matrix4Xd waypoints;
  /** Piece durations, M. */
  Eigen::VectorXd durations;
};

/** Options of the resampling. */
struct WarmStartOptions {
  /** Target path length per piece, m. */
  double pieceLength = 2.0;
  int minPieces = 2, maxPieces = 80;
  /** Cruise speed used when the front-end gives no usable times, m/s. */
  double fallbackSpeed = 1.0;
};

/** Resamples `result` (>= 2 waypoints). Uses the front-end's time stamps when they increase
 *  strictly, else times from arc length at the fallback speed; cubic Hermite interpolation
 *  where the front-end gives velocities, linear otherwise. Radii are taken as given (the caller
 *  overrides them in the fixed modes). InputError when fewer than two waypoints. */
WarmStart makeWarmStart(const FrontEndResult& result, const WarmStartOptions& options);

/** The warm start through `pins` (the repair of a retry, plugins/api/optimizer.h): makeWarmStart,
 *  then each pin is placed at the time of the front-end path point nearest to it, and the piece
 *  containing that time is split there with the pin as the new interior waypoint; within a
 *  quarter piece of an interior waypoint, that waypoint becomes the pin instead (no short
 *  pieces). Pins in the first or last quarter piece of the path are dropped. `pinned` receives
 *  the pins' waypoint indices (columns of the result), ascending. */
WarmStart makePinnedWarmStart(const FrontEndResult& result, const WarmStartOptions& options,
                              const std::vector<PathPin>& pins, std::vector<int>& pinned);

}  // namespace morphplan
