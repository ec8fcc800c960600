#include "plugins/frontends/frontend_common.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <exception>
#include <vector>

#include "core/errors.h"

namespace morphplan {

void seedOmpl(std::uint64_t seed) {
  std::uint32_t s = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  if (s == 0) s = 1;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(s);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
}

std::optional<double> resolveGoalRadius(const PlanningProblem& problem,
                                        const std::function<bool(double)>& freeAt) {
  const double lo = problem.lowerRadius(), hi = problem.upperRadius();
  const double r0 = std::clamp(problem.goalRadius, lo, hi);
  if (freeAt(r0)) return r0;
  if (problem.radiusMode != RadiusMode::Adaptive) return std::nullopt;
  for (double r = r0 - 0.005; r > lo - 0.005 + 1e-12; r -= 0.005) {
    const double rc = std::max(r, lo);
    if (freeAt(rc)) return rc;
  }
  return std::nullopt;
}

FrontEndRun::FrontEndRun(const PlanningProblem& problem, const std::string& frontEndName)
    : t0_(std::chrono::steady_clock::now()), budgetS_(problem.timeBudgetS) {
  if (!problem.collision.clearance || !problem.scene || !problem.robot)
    throw InputError(frontEndName, "the planning problem has no collision models, scene or robot");
  result_.frontend = frontEndName;
}

double FrontEndRun::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

double FrontEndRun::remainingBudget() const {
  return std::max(1e-3, budgetS_ - elapsed());
}

bool FrontEndRun::outOfTime() const {
  return elapsed() >= 0.95 * budgetS_;
}

FrontEndResult FrontEndRun::finish(PlanStatus status, const std::string& message) {
  result_.status = status;
  result_.message = message;
  result_.stats.wallTimeS = elapsed();
  return result_;
}

ompl::base::PlannerTerminationCondition budgetTermination(double seconds, std::function<std::size_t()> count,
                                                          std::size_t limit) {
  ompl::base::PlannerTerminationCondition ptc = ompl::base::timedPlannerTerminationCondition(seconds);
  if (limit == 0 || !count) return ptc;
  return ompl::base::plannerOrTerminationCondition(
      ptc, ompl::base::PlannerTerminationCondition(
               [count = std::move(count), limit] { return count() >= limit; }));
}

std::map<std::string, std::string> readOmplPlannerParams(const Params& params,
                                                         const std::set<std::string>& ownKeys,
                                                         ompl::base::ParamSet& probe,
                                                         const std::string& plannerName) {
  std::map<std::string, std::string> out;
  for (const std::string& key : params.keys()) {
    if (ownKeys.count(key)) continue;
    if (!probe.hasParam(key)) {
      std::vector<std::string> known;
      probe.getParamNames(known);
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(params.context() + "." + key,
                       "not a parameter of OMPL's " + plannerName + " (its parameters: " + list + ")");
    }
    const YAML::Node value = params.raw(key);
    if (!value.IsScalar()) throw InputError(params.context() + "." + key, "expected a scalar value");
    const std::string text = value.as<std::string>();
    bool accepted = false;
    try {
      accepted = probe.setParam(key, text);
    } catch (const std::exception&) {
      accepted = false;
    }
    if (!accepted)
      throw InputError(params.context() + "." + key,
                       "OMPL's " + plannerName + " rejected the value '" + text + "'");
    out[key] = text;
  }
  return out;
}

Waypoint kinodynamicWaypoint(double t, const Eigen::Vector4d& p, const Eigen::Vector4d& v) {
  Waypoint w;
  w.t = t;
  w.p = p.head<3>();
  w.r = p[3];
  w.v = v.head<3>();
  w.vr = v[3];
  w.hasVelocity = true;
  return w;
}

bool hasMovingObstacles(const PlanningProblem& problem) {
  return problem.scene && !problem.scene->dynamicObstacles.empty();
}

}  // namespace morphplan
