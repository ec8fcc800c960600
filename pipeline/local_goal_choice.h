#pragma once
// Where the next replan ends (issue 16): a rest point on the global guide, walked out to the
// horizon or the first point not known free, where the body fits in the known map. A rest point
// that keeps a stand-off from what is not known free is tried first (from there the camera, with
// its min range and narrow field of view, sees more than from right in front of a wall), then
// the safety margin alone; when no guide point fits either way, the nearest known-free point
// within 1 m that fits with the stand-off at r_min (the robot backs off).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "collision/known_map.h"
#include "pipeline/global_guide.h"

namespace morphplan {

/** What the choice needs besides the path and the map. */
struct LocalGoalSettings {
  /** Arc length of the guide walked, m. */
  double horizonM = 12.0;
  /** The body radius range, m. */
  double rLow = 0.0, rHigh = 0.0;
  /** Clearance required at the rest point (the pipeline's safety margin), and the extra
   *  stand-off tried first, m. */
  double margin = 0.0, standoffM = 0.25;
  /** Lattice step of the back-off search (the map resolution), m. */
  double stepM = 0.1;
};

/** The local goal on `guidePath` for a robot at `from`, or nothing when no point fits. */
std::optional<LocalGoal> chooseLocalGoal(const std::vector<Eigen::Vector3d>& guidePath,
                                         const Eigen::Vector3d& from, const KnownMap& map,
                                         const LocalGoalSettings& settings);

}  // namespace morphplan
