#pragma once
// `morphplan view --fly DIR`: a `morphplan fly` output folder as viewer data. The flight
// (log.csv) becomes a log with the reference, the flown path and attitude; the timeline (events,
// every committed trajectory, the map voxels each scan revealed, the fly.json summary) the `fly`
// block of the page data (docs/VIEWER.md).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace morphplan::app {

/** What the viewer shows of one flight folder. */
struct FlyView {
  /** The flight as a log entry of the page data (`logs[]`: one series "flight", reference vs
   *  flown, with the attitude `q` (w, x, y, z per row) for the robot; `fly: true`). */
  nlohmann::json log;
  /** `fly`: events [{name, t}] (every event of log.csv), reveals {t: scan times, count:
   *  voxels revealed up to and including each scan, p: x, y, z per voxel}, reveals_total (rows
   *  of map_reveals.csv), summary (fly.json as written), trajectories [{label, kind, t0,
   *  discontinuity, t, p, r}] (every commit, global times). */
  nlohmann::json timeline;
};

/** Reads DIR/fly.json, log.csv, committed.csv and map_reveals.csv (InputError naming a missing
 *  or malformed one); keeps the first `maxReveals` revealed voxels and at most
 *  `maxTrajectorySamples` committed-trajectory samples (each commit thinned alike, its ends kept). */
FlyView readFlyView(const std::string& dir, std::size_t maxReveals = 300000,
                    std::size_t maxTrajectorySamples = 200000);

}  // namespace morphplan::app
