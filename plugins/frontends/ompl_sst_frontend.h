#pragma once
// Kinodynamic front-end from OMPL's control-based SST over the same 8-D double integrator as
// the A* (x, y, z, r and their rates, accelerations as controls), with exact propagation, the
// full-shape clearance swept along every propagation step, and an OBVP connection from the
// reached goal region to the goal at rest (accepted only within all limits and collision-free).
#include <map>
#include <string>

#include "core/params.h"
#include "plugins/api/frontend.h"

namespace morphplan {

/** Options (pipeline keys in brackets; other keys go to OMPL's SST ParamSet). */
struct OmplSstConfig {
  /** Propagation step, s [propagation_step_s]; control durations in steps [min_control_steps,
   * max_control_steps]. */
  double propagationStep = 0.1;
  int minControlSteps = 2, maxControlSteps = 10;
  /** Goal region: position + radius distance + velocityWeight * speed below tolerance
   *  [goal_tolerance_m, velocity_goal_weight]. */
  double goalTolerance = 0.5, velocityGoalWeight = 0.1;
  /** As in the geometric front-ends [max_state_checks]. */
  int maxStateChecks = 0;
  /** Waypoint spacing inside one control, s [output_dt]. */
  double outputDt = 0.2;
  /** Time weight of the final OBVP connection [w_time]. */
  double wTime = 10.0;
  /** Radius regularisation weight of SST's objective (length + a ((r - r_max)/r_max)^2 along it)
   * [radius_weight]. */
  double radiusWeight = 20.0;
  std::map<std::string, std::string> plannerParams;
  /** Reads and validates the options. */
  static OmplSstConfig fromParams(const Params& params);
};

/** The SST front-end. */
class OmplSstFrontEnd : public FrontEnd {
 public:
  OmplSstFrontEnd(OmplSstConfig config, std::string name = "ompl_sst");
  FrontEndResult plan(const PlanningProblem& problem) override;

 private:
  OmplSstConfig config_;
  std::string name_;
};

}  // namespace morphplan
