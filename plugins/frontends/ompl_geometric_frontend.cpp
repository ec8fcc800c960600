#include "plugins/frontends/ompl_geometric_frontend.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/errors.h"
#include "plugins/frontends/frontend_common.h"
#include "plugins/frontends/radius_objective.h"
#include "plugins/frontends/time_allocation.h"
#include "state_spaces/full_shape_motion_validator.h"
#include "state_spaces/full_shape_validity_checker.h"
#include "state_spaces/position_radius_state_space.h"

namespace morphplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Allocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

/** PRM / PRM* with a single-threaded solve. OMPL's PRM::solve grows the roadmap while a second
 *  thread looks for a solution and stops growing when that thread succeeds, so where it stops
 *  depends on thread timing. solveWithin() instead adds `milestones` roadmap milestones (growRoadmap,
 *  stopped on the milestone count) in the calling thread, looking for the best start-goal path
 *  after every chunk, and stops early only when the objective is satisfied or `ptc` fires. */
class WorkLimitedPrm : public og::PRM {
 public:
  WorkLimitedPrm(const ob::SpaceInformationPtr& si, bool star) : og::PRM(si, star) {
    if (star) setName("PRMstar");
  }

  ob::PlannerStatus solveWithin(const ob::PlannerTerminationCondition& ptc, std::size_t milestones) {
    checkValidity();
    auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
    if (!goal) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    while (const ob::State* st = pis_.nextStart()) startM_.push_back(addMilestone(si_->cloneState(st)));
    if (startM_.empty()) return ob::PlannerStatus::INVALID_START;
    if (!goal->couldSample()) return ob::PlannerStatus::INVALID_GOAL;
    if (goalM_.empty()) {
      if (const ob::State* st = pis_.nextGoal(ptc)) goalM_.push_back(addMilestone(si_->cloneState(st)));
    }
    if (goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
    bestCost_ = opt_->infiniteCost();
    ob::PathPtr best;
    bool satisfied = false;
    const std::size_t target = milestoneCount() + milestones;
    constexpr std::size_t kChunk = 100;
    while (!ptc && milestoneCount() < target) {
      const std::size_t next = std::min(target, milestoneCount() + kChunk);
      growRoadmap(ob::plannerOrTerminationCondition(
          ptc, ob::PlannerTerminationCondition([this, next] { return milestoneCount() >= next; })));
      // The roadmap only grows, so the newest shortest path is the best so far.
      ob::PathPtr path;
      satisfied = maybeConstructSolution(startM_, goalM_, path);
      if (path) best = path;
      if (satisfied) break;
    }
    if (!best) return ob::PlannerStatus::TIMEOUT;
    ob::PlannerSolution solution(best);
    solution.setPlannerName(getName());
    solution.setOptimized(opt_, bestCost_, satisfied);
    pdef_->addSolutionPath(solution);
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
};

/** LazyPRM / LazyPRM*: OMPL's solve is single-threaded; solveWithin() stops it after `samples`
 *  more roadmap samples (or on `ptc`). OMPL 1.5.2's ~LazyPRM frees none of the roadmap's states
 *  (LeakSanitizer: every milestone), so the destructor clears the roadmap first. */
class WorkLimitedLazyPrm : public og::LazyPRM {
 public:
  WorkLimitedLazyPrm(const ob::SpaceInformationPtr& si, bool star) : og::LazyPRM(si, star) {
    if (star) setName("LazyPRMstar");
  }
  ~WorkLimitedLazyPrm() override { clear(); }

  ob::PlannerStatus solveWithin(const ob::PlannerTerminationCondition& ptc, std::size_t samples) {
    const unsigned long target = iterations_ + samples;
    return solve(ob::plannerOrTerminationCondition(
        ptc, ob::PlannerTerminationCondition([this, target] { return iterations_ >= target; })));
  }
};

const std::map<std::string, Allocator>& plannerTable() {
  static const std::map<std::string, Allocator> table = {
      {"RRTConnect", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTConnect>(si); }},
      {"RRT", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRT>(si); }},
      {"RRTstar", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTstar>(si); }},
      {"InformedRRTstar",
       [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::InformedRRTstar>(si); }},
      {"SORRTstar", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::SORRTstar>(si); }},
      {"BITstar", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BITstar>(si); }},
      {"ABITstar", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::ABITstar>(si); }},
      {"AITstar", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::AITstar>(si); }},
      {"PRM", [](const ob::SpaceInformationPtr& si) { return std::make_shared<WorkLimitedPrm>(si, false); }},
      {"PRMstar",
       [](const ob::SpaceInformationPtr& si) { return std::make_shared<WorkLimitedPrm>(si, true); }},
      {"LazyPRM",
       [](const ob::SpaceInformationPtr& si) { return std::make_shared<WorkLimitedLazyPrm>(si, false); }},
      {"LazyPRMstar",
       [](const ob::SpaceInformationPtr& si) { return std::make_shared<WorkLimitedLazyPrm>(si, true); }},
      {"FMT", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::FMT>(si); }},
      {"BFMT", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BFMT>(si); }},
      {"KPIECE1", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::KPIECE1>(si); }},
  };
  return table;
}

}  // namespace

ob::PlannerPtr makeOmplGeometricPlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  const auto it = plannerTable().find(name);
  return it == plannerTable().end() ? nullptr : it->second(si);
}

bool isOmplRoadmapPlanner(const std::string& name) {
  return name == "PRM" || name == "PRMstar" || name == "LazyPRM" || name == "LazyPRMstar";
}

std::vector<std::string> omplGeometricPlannerNames() {
  std::vector<std::string> out;
  for (const auto& kv : plannerTable()) out.push_back(kv.first);
  return out;
}

OmplGeometricConfig readOmplGeometricConfig(const std::string& planner, const Params& params) {
  OmplGeometricConfig c;
  c.planner = planner;
  c.metricRadiusWeight = params.getPositive("metric_radius_weight", c.metricRadiusWeight);
  c.radiusWeight = params.getPositive("radius_weight", c.radiusWeight, true);
  c.simplify = params.getBool("simplify", c.simplify);
  c.maxStateChecks = params.getInt("max_state_checks", c.maxStateChecks, 0);
  c.costThreshold = params.getPositive("cost_threshold", c.costThreshold, true);
  c.waypointSpacing = params.getPositive("waypoint_spacing_m", c.waypointSpacing);
  std::set<std::string> own = {"metric_radius_weight", "radius_weight",  "simplify",
                               "max_state_checks",     "cost_threshold", "waypoint_spacing_m"};
  if (isOmplRoadmapPlanner(planner)) {
    c.roadmapSamples = params.getInt("roadmap_samples", c.roadmapSamples, 0);
    own.insert("roadmap_samples");
  }
  // Validate the remaining keys against a throw-away instance of the planner.
  seedOmpl(1);
  auto space = std::make_shared<PositionRadiusStateSpace>(0.1, 0.2);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  ob::PlannerPtr probe = makeOmplGeometricPlanner(planner, si);
  if (!probe) throw InputError(params.context(), "unknown OMPL planner '" + planner + "'");
  c.plannerParams = readOmplPlannerParams(params, own, probe->params(), planner);
  return c;
}

namespace {

// Solves within `ptc`; the work-limited roadmap planners also stop at a roadmap size
// (`roadmapSamples`, <= 0: their default), so their result does not depend on the clock.
ob::PlannerStatus solveWithin(ob::Planner& planner, const ob::PlannerTerminationCondition& ptc,
                              int roadmapSamples) {
  auto samples = [roadmapSamples](int fallback) {
    return static_cast<std::size_t>(roadmapSamples > 0 ? roadmapSamples : fallback);
  };
  if (auto* prm = dynamic_cast<WorkLimitedPrm*>(&planner))
    return prm->solveWithin(ptc, samples(kDefaultPrmMilestones));
  if (auto* lazy = dynamic_cast<WorkLimitedLazyPrm*>(&planner))
    return lazy->solveWithin(ptc, samples(kDefaultLazyPrmSamples));
  return planner.solve(ptc);
}

// Up to three rounds of vertex reduction and shortcutting; the planner's path when the result
// is invalid or costlier (simplification may only make things better).
og::PathGeometric simplifiedPath(const ob::SpaceInformationPtr& si, const ob::ProblemDefinition& pdef,
                                 const ob::OptimizationObjectivePtr& objective,
                                 const og::PathGeometric& path) {
  og::PathGeometric simplified(path);
  og::PathSimplifier simplifier(si, pdef.getGoal(), objective);
  for (int round = 0; round < 3; ++round) {
    const bool a = simplifier.reduceVertices(simplified);
    const bool b = simplifier.shortcutPath(simplified);
    if (!a && !b) break;
  }
  if (!simplified.check() || objective->isCostBetterThan(path.cost(objective), simplified.cost(objective)))
    return path;
  return simplified;
}

}  // namespace

OmplGeometricFrontEnd::OmplGeometricFrontEnd(OmplGeometricConfig config, std::string name)
    : config_(std::move(config)), name_(std::move(name)) {}

FrontEndResult OmplGeometricFrontEnd::plan(const PlanningProblem& problem) {
  FrontEndRun run(problem, name_);
  FrontEndResult& res = run.result();
  if (hasMovingObstacles(problem))
    return run.finish(PlanStatus::DynamicUnsupported,
                      "this planner searches space only, not time; the scene has moving obstacles");

  seedOmpl(problem.seed);
  const double lo = problem.lowerRadius(), hi = problem.upperRadius();
  auto space = std::make_shared<PositionRadiusStateSpace>(lo, hi, config_.metricRadiusWeight);
  space->setPositionBounds(problem.scene->bounds.min, problem.scene->bounds.max);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto checker = std::make_shared<FullShapeValidityChecker>(si, problem.collision.clearance,
                                                            problem.scene->bounds, problem.safetyMargin);
  si->setStateValidityChecker(checker);
  si->setMotionValidator(std::make_shared<FullShapeMotionValidator>(si, checker));
  si->setup();

  ob::ScopedState<PositionRadiusStateSpace> start(space), goal(space);
  start->setPosition(problem.startPosition);
  start->setRadius(std::clamp(problem.startRadius, lo, hi));
  if (!checker->isValid(start.get()))
    return run.finish(PlanStatus::StartInCollision,
                      "the start state violates the safety margin or the bounds");
  goal->setPosition(problem.goalPosition);
  const auto goalRadius = resolveGoalRadius(problem, [&](double r) {
    goal->setRadius(r);
    return checker->isValid(goal.get());
  });
  if (!goalRadius)
    return run.finish(PlanStatus::GoalInCollision, "the goal violates the safety margin or the bounds");
  goal->setRadius(*goalRadius);

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, 1e-6);
  auto objective =
      std::make_shared<RadiusRegularisedObjective>(si, config_.radiusWeight, problem.robot->maxRadius());
  objective->setCostThreshold(ob::Cost(
      config_.costThreshold > 0.0 ? config_.costThreshold : -std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner = makeOmplGeometricPlanner(config_.planner, si);
  planner->params().setParams(config_.plannerParams);
  planner->setProblemDefinition(pdef);
  planner->setup();

  const ob::PlannerTerminationCondition ptc = budgetTermination(
      run.remainingBudget(), [checker] { return checker->evaluations(); },
      static_cast<std::size_t>(config_.maxStateChecks));
  const ob::PlannerStatus status = solveWithin(*planner, ptc, config_.roadmapSamples);
  // OMPL's PlannerData copy of a PRM roadmap can take longer than the search itself, so the
  // node statistic is the number of full-shape clearance evaluations (states and sweeps).
  res.stats.expandedNodes = checker->evaluations();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution())
    return run.fail(std::string("OMPL ") + config_.planner + ": " + status.asString());
  const auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  const og::PathGeometric simplified = config_.simplify ? simplifiedPath(si, *pdef, objective, *path) : *path;
  std::vector<Eigen::Vector4d> vertices;
  for (std::size_t i = 0; i < simplified.getStateCount(); ++i) {
    const auto* s = simplified.getState(i)->as<PositionRadiusStateSpace::StateType>();
    Eigen::Vector4d x;
    x << s->getPosition(), std::clamp(s->getRadius(), lo, hi);
    vertices.push_back(x);
  }
  res.waypoints = allocateTimes(vertices, problem.limits, config_.waypointSpacing);
  res.stats.cost = simplified.cost(objective).value();
  res.stats.pathLength = polylineLength(res.waypoints);
  return run.finish(PlanStatus::Success, "");
}

}  // namespace morphplan
