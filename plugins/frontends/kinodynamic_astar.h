#pragma once
// Scalable kinodynamic A* (paper Sec. IV-A): a hybrid A* over X = [p, r, v, v_r] with
// constant-acceleration primitives in x, y, z and r, pruned by the dynamic limits, the radius
// range of the mode and the full-shape clearance, with the OBVP heuristic and an analytic shot to
// the goal that is only accepted when it is collision-free AND within every limit.
#include <string>

#include "plugins/api/frontend.h"
#include "plugins/frontends/kinodynamic_astar_config.h"
#include "plugins/frontends/kinodynamic_heuristic.h"

namespace morphplan {

/** The kinodynamic A* front-end. */
class KinodynamicAStar : public FrontEnd {
 public:
  /** @param name registered name reported in results. */
  explicit KinodynamicAStar(KinodynamicAStarConfig config, std::string name = "kinodynamic_astar");
  FrontEndResult plan(const PlanningProblem& problem) override;
  /** True: the search carries time in its nodes and checks every primitive against the moving
   *  obstacles at the times it is flown (astar_time_checker.h). */
  bool handlesMovingObstacles() const override { return true; }
  /** The configuration. */
  const KinodynamicAStarConfig& config() const { return config_; }

 private:
  KinodynamicAStarConfig config_;
  std::string name_;
};

}  // namespace morphplan
