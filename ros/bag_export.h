#pragma once
// `morphplan export --rosbag`: a plan (and optionally a flight's track CSV) written as a rosbag
// with the topics and times the planner and simulator nodes publish, so it replays in RViz.
#include <string>

namespace morphplan::rosio {

/** What a bag export wrote. */
struct BagExportSummary {
  /** Messages per topic, in the order written. */
  std::size_t planMessages = 0, trackRows = 0;
};

/** Writes `bagPath` from `planPath` (and `trackCsvPath` when not empty). The plan's topics are
 *  stamped at `startTime` (reference time 0); track rows at startTime + t. The bag is written
 *  to a temporary name and renamed, so a failure leaves no partial bag. InputError naming the
 *  file on a bad plan, CSV or output path. */
BagExportSummary exportRosbag(const std::string& bagPath, const std::string& planPath,
                              const std::string& trackCsvPath, double startTime = 1.0);

}  // namespace morphplan::rosio
