#pragma once
// Front-ends from OMPL's geometric planners over PositionRadiusStateSpace: the planner is
// chosen by name, its parameters are OMPL's own (ParamSet), the objective is path length plus
// the radius regularisation, the result is simplified and time-allocated.
#include <ompl/base/Planner.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/params.h"
#include "plugins/api/frontend.h"

namespace morphplan {

/** Options of the geometric front-ends (pipeline keys in brackets; any other key is passed
 *  to the OMPL planner's ParamSet and must be one of its parameters). */
struct OmplGeometricConfig {
  /** OMPL planner class name, e.g. "RRTConnect". */
  std::string planner = "RRTConnect";
  /** Weight of |dr| in the state-space metric [metric_radius_weight]. */
  double metricRadiusWeight = 1.0;
  /** Weight a of the radius regularisation in the objective [radius_weight]. */
  double radiusWeight = 20.0;
  /** Shortcut the path with OMPL's PathSimplifier [simplify]. */
  bool simplify = true;
  /** Stop after this many state validity evaluations as well as at the time budget, so that
   *  anytime planners give reproducible results (0: time only) [max_state_checks]. */
  int maxStateChecks = 0;
  /** PRM family only: milestones (PRM, PRM*) or lazy samples (LazyPRM, LazyPRM*) to add before the
   *  best roadmap path is returned; the roadmap is grown single-threaded, so the same seed gives the
   *  same roadmap and path, with the time budget as a hard cap (0: kDefaultPrmMilestones or
   *  kDefaultLazyPrmSamples) [roadmap_samples]. */
  int roadmapSamples = 0;
  /** Stop when a path at most this cost is found (0: run the whole budget) [cost_threshold]. */
  double costThreshold = 0.0;
  /** Largest spacing of the output waypoints, m [waypoint_spacing_m]. */
  double waypointSpacing = 1.0;
  /** OMPL planner parameters, by OMPL name. */
  std::map<std::string, std::string> plannerParams;
};

/** Default work limits of the PRM family (roadmap_samples = 0). Measured on a generated 40 m
 *  narrow_gaps scene (Release, 2-core VM, docs/benchmarks/hardening.md): PRM* with 1,500 milestones
 *  solved 5/5 seeds in 0.15 s median; LazyPRM* with 700 samples solved 2/2 in 0.26-0.30 s (1,500
 *  samples took 1.4-2.1 s, past the shipped 1 s budget). */
constexpr int kDefaultPrmMilestones = 1500;
constexpr int kDefaultLazyPrmSamples = 700;

/** True for the planners that take roadmap_samples (PRM, PRMstar, LazyPRM, LazyPRMstar). */
bool isOmplRoadmapPlanner(const std::string& name);

/** Creates an OMPL geometric planner by class name; nullptr for an unknown name. The PRM family
 *  comes as morphplan subclasses that add a single-threaded, work-limited solve and free their
 *  roadmap on destruction (OMPL 1.5.2's ~LazyPRM does not). */
ompl::base::PlannerPtr makeOmplGeometricPlanner(const std::string& name,
                                                const ompl::base::SpaceInformationPtr& si);
/** The planner names makeOmplGeometricPlanner knows. */
std::vector<std::string> omplGeometricPlannerNames();

/** Reads the options; checks every non-own key against the planner's OMPL parameters
 *  (InputError naming the key, with the valid names). */
OmplGeometricConfig readOmplGeometricConfig(const std::string& planner, const Params& params);

/** A geometric OMPL front-end. */
class OmplGeometricFrontEnd : public FrontEnd {
 public:
  OmplGeometricFrontEnd(OmplGeometricConfig config, std::string name);
  FrontEndResult plan(const PlanningProblem& problem) override;

 private:
  OmplGeometricConfig config_;
  std::string name_;
};

}  // namespace morphplan
