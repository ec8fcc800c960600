#pragma once
// RViz markers of a plan: the centre line coloured by ring radius, the body cylinder at regular
// intervals, the payload box at the same poses, and the narrowest passages (radius minima).
#include <visualization_msgs/MarkerArray.h>

#include <optional>
#include <string>
#include <vector>

#include "core/payload.h"
#include "core/trajectory.h"

namespace morphplan::rosio {

/** How the markers are drawn. */
struct MarkerOptions {
  /** Radius range of the colour map (blue at rMin, red at rMax), m. */
  double rMin = 0.131, rMax = 0.211;
  /** Time between drawn body cylinders, s. */
  double bodyIntervalS = 0.5;
  /** Ring thickness of the drawn body cylinder, m. */
  double bodyHeightM = 0.04;
  /** A radius minimum counts as a narrow passage when it is below rMax by at least this, m. */
  double narrowMarginM = 0.01;
};

/** The marker array of a plan's samples (namespaces `path`, `body`, `payload`, `narrow`). A
 *  leading DELETEALL clears the markers of the previous plan. */
visualization_msgs::MarkerArray planMarkers(const std::vector<FlatSample>& samples,
                                            const std::optional<Payload>& payload, const std::string& frameId,
                                            const ros::Time& stamp, const MarkerOptions& options = {});

/** Indices of the samples where the radius has a local minimum at least `margin` below `rMax`
 *  (one index per plateau), i.e. where the ring squeezes through a passage. */
std::vector<std::size_t> narrowestSamples(const std::vector<FlatSample>& samples, double rMax, double margin);

}  // namespace morphplan::rosio
