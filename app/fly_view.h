#pragma once
// `morphplan view --fly DIR`: a `morphplan fly` output folder as viewer data. The committed
// trajectories become plans (front-end style paths over global time, every k-th plan and every
// safe stop), the flight (log.csv) a log with the reference and the flown path, and the
// timeline (events and the map voxels each scan revealed) a `fly` block of the page data.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/plan_record.h"

namespace morphplan::app {

/** What the viewer shows of one flight folder. */
struct FlyView {
  /** Committed trajectories as plans (waypoints at the committed.csv samples, global time). */
  std::vector<PlanRecord> plans;
  /** Labels ("commit 12 @ 1.30 s (plan)") to use as the plans' file names. */
  std::vector<std::string> labels;
  /** The flight as a log entry of the page data (`logs[]`: one series, reference vs flown). */
  nlohmann::json log;
  /** `fly`: summary (fly.json), events [{t, name}], reveals [{t, p: [x, y, z]}] (capped). */
  nlohmann::json timeline;
};

/** Reads DIR/fly.json, log.csv, committed.csv and map_reveals.csv (InputError naming a missing
 *  or malformed one); keeps at most `maxPlans` committed trajectories (every safe stop, the
 *  plans evenly thinned) and `maxReveals` revealed voxels. */
FlyView readFlyView(const std::string& dir, std::size_t maxPlans = 40, std::size_t maxReveals = 20000);

}  // namespace morphplan::app
