// An example third-party plugin: a front-end that proposes the straight segment from start to
// goal, sampled and timed at a constant cruise speed, and reports no_path when any sample of
// the segment lacks clearance. It exists to show (and test) the plugin entry point.
#include <cmath>

#include "plugins/api/registry.h"

namespace {

using namespace morphplan;

class StraightLineFrontEnd : public FrontEnd {
 public:
  StraightLineFrontEnd(double speed, double step) : speed_(speed), step_(step) {}

  FrontEndResult plan(const PlanningProblem& problem) override {
    FrontEndResult result;
    result.frontend = "straight_line";
    const Eigen::Vector3d delta = problem.goalPosition - problem.startPosition;
    const double length = delta.norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      Waypoint w;
      w.p = problem.startPosition + s * delta;
      w.r = problem.startRadius + s * (problem.goalRadius - problem.startRadius);
      w.t = s * length / speed_;
      if (problem.collision.clearance &&
          problem.collision.clearance->clearance(w.p, w.r) < problem.safetyMargin) {
        result.status = PlanStatus::NoPath;
        result.waypoints.clear();
        result.message = "segment blocked";
        return result;
      }
      result.waypoints.push_back(w);
    }
    result.status = PlanStatus::Success;
    result.stats.pathLength = length;
    result.stats.cost = length;
    return result;
  }

 private:
  double speed_, step_;
};

}  // namespace

extern "C" __attribute__((visibility("default"))) int morphplan_register_plugins(
    morphplan::PluginRegistry* registry, int apiVersion) {
  if (apiVersion != MORPHPLAN_PLUGIN_API_VERSION) return 1;
  registry->addFrontEnd(
      "straight_line",
      [](const morphplan::Params& p) {
        return std::make_unique<StraightLineFrontEnd>(p.getPositive("speed", 1.0),
                                                      p.getPositive("step_m", 0.05));
      },
      "example plugin: straight segment if it is free");
  return 0;
}
