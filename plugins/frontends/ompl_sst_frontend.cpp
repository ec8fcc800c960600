#include "plugins/frontends/ompl_sst_frontend.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <set>

#include "core/errors.h"
#include "plugins/frontends/frontend_common.h"
#include "plugins/frontends/kinodynamic_astar.h"
#include "plugins/frontends/kinodynamic_heuristic.h"
#include "state_spaces/clearance_sweep.h"
#include "state_spaces/full_shape_validity_checker.h"

namespace morphplan {

namespace ob = ompl::base;
namespace oc = ompl::control;
using Vec4 = Eigen::Vector4d;

namespace {

struct X8 {
  Vec4 p, v;
};

X8 read(const ob::State* s) {
  const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {Vec4(x[0], x[1], x[2], x[3]), Vec4(x[4], x[5], x[6], x[7])};
}

void write(ob::State* s, const Vec4& p, const Vec4& v) {
  double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < 4; ++i) {
    x[i] = p[i];
    x[4 + i] = v[i];
  }
}

Vec4 control(const oc::Control* c) {
  const double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
  return {u[0], u[1], u[2], u[3]};
}

/** Accelerations uniform in the ball ||a|| <= a_max (x, y, z) times [-alpha, alpha] (r). */
class BallControlSampler : public oc::ControlSampler {
 public:
  BallControlSampler(const oc::ControlSpace* space, double maxAcc, double maxRadiusAcc, bool fixedRadius)
      : oc::ControlSampler(space), maxAcc_(maxAcc), maxRadiusAcc_(maxRadiusAcc), fixedRadius_(fixedRadius) {}
  void sample(oc::Control* c) override {
    double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    do {
      for (int i = 0; i < 3; ++i) u[i] = rng_.uniformReal(-maxAcc_, maxAcc_);
    } while (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] > maxAcc_ * maxAcc_);
    u[3] = fixedRadius_ ? 0.0 : rng_.uniformReal(-maxRadiusAcc_, maxRadiusAcc_);
  }

 private:
  double maxAcc_, maxRadiusAcc_;
  bool fixedRadius_;
};

/** Exact double-integrator step; a step whose swept body violates the margin yields NaN, which
 *  the validity checker rejects, so propagateWhileValid stops there. */
class DoubleIntegratorPropagator : public oc::StatePropagator {
 public:
  DoubleIntegratorPropagator(const oc::SpaceInformationPtr& si, const ShapeClearance& clr, double margin,
                             const BodyExtent& extent, const Bounds& bounds, double rLo, double rHi)
      : oc::StatePropagator(si),
        clr_(clr),
        margin_(margin),
        extent_(extent),
        bounds_(bounds),
        rLo_(rLo),
        rHi_(rHi) {}
  void propagate(const ob::State* state, const oc::Control* c, double duration,
                 ob::State* result) const override {
    const X8 x = read(state);
    const Vec4 u = control(c);
    const Vec4 p1 = x.p + x.v * duration + 0.5 * u * duration * duration;
    const Vec4 v1 = x.v + u * duration;
    write(result, p1, v1);
    if (!std::isfinite(x.p[0])) return;
    // The radius is quadratic along the step: its interior extremum must stay in range too.
    if (std::abs(u[3]) > 1e-12) {
      const double ts = -x.v[3] / u[3];
      if (ts > 0.0 && ts < duration) {
        const double r = x.p[3] + x.v[3] * ts + 0.5 * u[3] * ts * ts;
        if (r < rLo_ - 1e-9 || r > rHi_ + 1e-9) {
          result->as<ob::RealVectorStateSpace::StateType>()->values[0] = std::nan("");
          return;
        }
      }
    }
    const double speed =
        std::max(x.v.head<3>().norm(), v1.head<3>().norm()) + std::max(std::abs(x.v[3]), std::abs(v1[3]));
    const SweepResult sw = sweepClearance(
        clr_, margin_, speed * std::abs(duration), 2, -1.0,
        [&](double s, Eigen::Vector3d& p, double& r) {
          const double t = s * duration;
          const Vec4 q = x.p + x.v * t + 0.5 * u * t * t;
          p = q.head<3>();
          r = q[3];
        },
        [&](const Eigen::Vector3d& p, double r) { return extent_.slack(bounds_, p, r); });
    if (!sw.valid) result->as<ob::RealVectorStateSpace::StateType>()->values[0] = std::nan("");
  }

 private:
  const ShapeClearance& clr_;
  double margin_;
  BodyExtent extent_;
  Bounds bounds_;
  double rLo_, rHi_;
};

/** Path length plus the radius regularisation (as the geometric front-ends), on the 8-D state. */
class StateRadiusObjective : public ob::OptimizationObjective {
 public:
  StateRadiusObjective(const ob::SpaceInformationPtr& si, double weight, double rMax)
      : ob::OptimizationObjective(si), weight_(weight), rMax_(rMax) {}
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const X8 a = read(s1), b = read(s2);
    const double e0 = (a.p[3] - rMax_) / rMax_, e1 = (b.p[3] - rMax_) / rMax_;
    return ob::Cost((a.p.head<3>() - b.p.head<3>()).norm() *
                    (1.0 + weight_ * (e0 * e0 + e0 * e1 + e1 * e1) / 3.0));
  }

 private:
  double weight_, rMax_;
};

class NearGoal : public ob::GoalRegion {
 public:
  NearGoal(const ob::SpaceInformationPtr& si, const Vec4& goal, double velocityWeight, double tolerance)
      : ob::GoalRegion(si), goal_(goal), w_(velocityWeight) {
    threshold_ = tolerance;
  }
  double distanceGoal(const ob::State* s) const override {
    const X8 x = read(s);
    return (x.p.head<3>() - goal_.head<3>()).norm() + std::abs(x.p[3] - goal_[3]) + w_ * x.v.norm();
  }

 private:
  Vec4 goal_;
  double w_;
};

/** OMPL's SST. OMPL 1.5.2's SST::freeMemory deletes each witness but not the state and control
 *  its Motion(si) constructor allocated (LeakSanitizer: two allocations per witness, every run);
 *  this frees them before the base class deletes the witnesses. */
class LeakFreeSst : public oc::SST {
 public:
  using oc::SST::SST;
  ~LeakFreeSst() override { freeWitnessStates(); }
  void clear() override {
    freeWitnessStates();
    oc::SST::clear();
  }

 private:
  void freeWitnessStates() {
    if (!witnesses_) return;
    std::vector<Motion*> witnesses;
    witnesses_->list(witnesses);
    for (Motion* w : witnesses) {
      if (w->state_) si_->freeState(w->state_);
      if (w->control_) siC_->freeControl(w->control_);
      w->state_ = nullptr;
      w->control_ = nullptr;
    }
  }
};

// What the SST space and the goal connection share: the body's clearance, extent and bounds, the
// limits and the mode's radius range.
struct SstContext {
  const PlanningProblem& problem;
  const ShapeClearance& clr;
  BodyExtent extent;
  double lo, hi;
  bool fixedRadius;
};

// The control space information: the 8-D double integrator bounded by the scene, the radius
// range and the speed limits; controls in the acceleration ball; states valid within the limits
// and keeping the margin; exact propagation swept for collision. `checks` counts validity calls.
oc::SpaceInformationPtr makeSpaceInformation(const SstContext& ctx, const OmplSstConfig& config,
                                             const std::shared_ptr<std::atomic<std::size_t>>& checks) {
  const Bounds& bounds = ctx.problem.scene->bounds;
  const DynamicLimits& L = ctx.problem.limits;
  const double lo = ctx.lo, hi = ctx.hi;
  const bool fixedRadius = ctx.fixedRadius;
  auto space = std::make_shared<ob::RealVectorStateSpace>(8);
  ob::RealVectorBounds sb(8);
  for (int i = 0; i < 3; ++i) {
    sb.setLow(i, bounds.min[i]);
    sb.setHigh(i, bounds.max[i]);
    sb.setLow(4 + i, -L.maxVel);
    sb.setHigh(4 + i, L.maxVel);
  }
  sb.setLow(3, lo);
  sb.setHigh(3, std::max(hi, lo + 1e-9));
  sb.setLow(7, fixedRadius ? -1e-9 : -L.maxRadiusRate);
  sb.setHigh(7, fixedRadius ? 1e-9 : L.maxRadiusRate);
  space->setBounds(sb);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 4);
  ob::RealVectorBounds cb(4);
  for (int i = 0; i < 3; ++i) {
    cb.setLow(i, -L.maxAcc);
    cb.setHigh(i, L.maxAcc);
  }
  cb.setLow(3, fixedRadius ? -1e-9 : -L.maxRadiusAcc);
  cb.setHigh(3, fixedRadius ? 1e-9 : L.maxRadiusAcc);
  cspace->setBounds(cb);
  const double maxAcc = L.maxAcc, maxRadiusAcc = L.maxRadiusAcc;
  cspace->setControlSamplerAllocator([=](const oc::ControlSpace* s) {
    return std::make_shared<BallControlSampler>(s, maxAcc, maxRadiusAcc, fixedRadius);
  });
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  const double margin = ctx.problem.safetyMargin;
  const BodyExtent extent = ctx.extent;
  const ShapeClearance& clr = ctx.clr;
  si->setStateValidityChecker([=, &clr](const ob::State* s) {
    ++*checks;
    const X8 x = read(s);
    if (!x.p.allFinite()) return false;
    if (x.v.head<3>().norm() > L.maxVel || std::abs(x.v[3]) > L.maxRadiusRate + 1e-9) return false;
    if (x.p[3] < lo - 1e-9 || x.p[3] > hi + 1e-9) return false;
    return extent.inside(bounds, x.p.head<3>(), x.p[3]) && clr.clearance(x.p.head<3>(), x.p[3]) >= margin;
  });
  si->setStatePropagator(
      std::make_shared<DoubleIntegratorPropagator>(si, clr, margin, extent, bounds, lo, hi));
  si->setPropagationStepSize(config.propagationStep);
  si->setMinMaxControlDuration(static_cast<unsigned>(config.minControlSteps),
                               static_cast<unsigned>(config.maxControlSteps));
  si->setup();
  return si;
}

// The solution's controls sampled every output_dt into res.waypoints; adds their length and
// control effort.
void appendPathWaypoints(const oc::PathControl& path, double outputDt, FrontEndResult& res, double& length,
                         double& effort) {
  const auto waypoint = kinodynamicWaypoint;
  double t = 0.0;
  X8 x = read(path.getState(0));
  res.waypoints.push_back(waypoint(0.0, x.p, x.v));
  for (std::size_t i = 0; i < path.getControlCount(); ++i) {
    const Vec4 u = control(path.getControl(i));
    const double d = path.getControlDuration(i);
    const int pieces = std::max(1, static_cast<int>(std::ceil(d / outputDt - 1e-9)));
    effort += u.squaredNorm() * d;
    Eigen::Vector3d prev = x.p.head<3>();
    for (int k = 1; k <= pieces; ++k) {
      const double s = d * k / pieces;
      const Vec4 p = x.p + x.v * s + 0.5 * u * s * s, v = x.v + u * s;
      length += (p.head<3>() - prev).norm();
      prev = p.head<3>();
      res.waypoints.push_back(waypoint(t + s, p, v));
    }
    t += d;
    x = read(path.getState(i + 1));
  }
}

// The OBVP cubic from (p0, v0) to the goal at rest inside every limit and collision-free, over
// stretched optimum durations; T = 0 when already there.
bool goalShot(const SstContext& ctx, double wTime, const Vec4& p0, const Vec4& v0, const Vec4& goalP,
              double& T, Vec4& c2, Vec4& c3) {
  const DynamicLimits& L = ctx.problem.limits;
  const Bounds& bounds = ctx.problem.scene->bounds;
  const ObvpSolution sol =
      solveObvp(p0, v0, goalP, wTime, minimumDuration(p0, goalP, L.maxVel, L.maxRadiusRate));
  if (sol.duration <= 0.0) {
    T = 0.0;
    return true;
  }
  for (const double scale : {1.0, 1.3, 1.7, 2.2, 3.0, 4.0, 6.0}) {
    T = sol.duration * scale;
    if (!shotWithinLimits(p0, v0, goalP, T, L, ctx.lo, ctx.hi)) continue;
    obvpCoefficients(p0, v0, goalP, Vec4::Zero(), T, c2, c3);
    const SweepResult sw = sweepClearance(
        ctx.clr, ctx.problem.safetyMargin, (L.maxVel + L.maxRadiusRate) * T, 2, -1.0,
        [&](double s, Eigen::Vector3d& p, double& r) {
          const double tt = s * T;
          const Vec4 q = p0 + v0 * tt + c2 * tt * tt + c3 * tt * tt * tt;
          p = q.head<3>();
          r = q[3];
        },
        [&](const Eigen::Vector3d& p, double r) { return ctx.extent.slack(bounds, p, r); });
    if (sw.valid) return true;
  }
  return false;
}

// Connects the sampled path to the goal at rest with goalShot: from the reached state, or when
// that fails (overshoot of the radius range, braking beyond a_max) from one of the 200 waypoints
// before it, the path then cut there (its length and effort recounted). Fills the shot's
// waypoints and the total time t; false when no waypoint connects.
bool connectToGoal(const SstContext& ctx, const OmplSstConfig& config, const Vec4& goalP, FrontEndResult& res,
                   double& length, double& effort, double& t) {
  const std::size_t last = res.waypoints.size() - 1;
  for (std::size_t k = last + 1; k-- > 0 && last - k < 200;) {
    const Waypoint& w = res.waypoints[k];
    Vec4 p0, v0, c2, c3;
    p0 << w.p, w.r;
    v0 << w.v, w.vr;
    double T = 0.0;
    if (!goalShot(ctx, config.wTime, p0, v0, goalP, T, c2, c3)) continue;
    // Drop what follows waypoint k (its length and effort no longer count).
    for (std::size_t j = last; j > k; --j) length -= (res.waypoints[j].p - res.waypoints[j - 1].p).norm();
    res.waypoints.resize(k + 1);
    t = w.t;
    effort = 0.0;
    for (std::size_t j = 1; j <= k; ++j) {
      const Waypoint &a = res.waypoints[j - 1], &b = res.waypoints[j];
      Vec4 dv;
      dv << b.v - a.v, b.vr - a.vr;
      const double dt = b.t - a.t;
      if (dt > 0.0) effort += dv.squaredNorm() / dt;  // constant acceleration within each step
    }
    if (T > 0.0) {
      const int pieces = std::max(1, static_cast<int>(std::ceil(T / config.outputDt - 1e-9)));
      Eigen::Vector3d prev = p0.head<3>();
      for (int i = 1; i <= pieces; ++i) {
        const double s = T * i / pieces;
        const Vec4 p = p0 + v0 * s + c2 * s * s + c3 * s * s * s;
        const Vec4 v = v0 + 2.0 * c2 * s + 3.0 * c3 * s * s;
        length += (p.head<3>() - prev).norm();
        prev = p.head<3>();
        res.waypoints.push_back(i == pieces ? kinodynamicWaypoint(t + T, goalP, Vec4::Zero())
                                            : kinodynamicWaypoint(t + s, p, v));
      }
      for (int a = 0; a < 4; ++a) effort += obvpAxisEffort(p0[a], v0[a], goalP[a], 0.0, T);
      t += T;
    }
    return true;
  }
  return false;
}

std::set<std::string> ownKeys() {
  return {"propagation_step_s",   "min_control_steps", "max_control_steps", "goal_tolerance_m",
          "velocity_goal_weight", "max_state_checks",  "output_dt",         "w_time",
          "radius_weight"};
}

}  // namespace

OmplSstConfig OmplSstConfig::fromParams(const Params& params) {
  OmplSstConfig c;
  c.propagationStep = params.getPositive("propagation_step_s", c.propagationStep);
  c.minControlSteps = params.getInt("min_control_steps", c.minControlSteps, 1, 1000);
  c.maxControlSteps = params.getInt("max_control_steps", c.maxControlSteps, c.minControlSteps, 10000);
  c.goalTolerance = params.getPositive("goal_tolerance_m", c.goalTolerance);
  c.velocityGoalWeight = params.getPositive("velocity_goal_weight", c.velocityGoalWeight, true);
  c.maxStateChecks = params.getInt("max_state_checks", c.maxStateChecks, 0);
  c.outputDt = params.getPositive("output_dt", c.outputDt);
  c.wTime = params.getPositive("w_time", c.wTime);
  c.radiusWeight = params.getPositive("radius_weight", c.radiusWeight, true);
  seedOmpl(1);
  auto space = std::make_shared<ob::RealVectorStateSpace>(8);
  space->setBounds(-1.0, 1.0);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 4);
  cspace->setBounds(ob::RealVectorBounds(4));
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  LeakFreeSst probe(si);
  c.plannerParams = readOmplPlannerParams(params, ownKeys(), probe.params(), "SST");
  return c;
}

OmplSstFrontEnd::OmplSstFrontEnd(OmplSstConfig config, std::string name)
    : config_(std::move(config)), name_(std::move(name)) {}

namespace {

// The start's [v, v_r] inside the state space's limits: a stitched start may sit at (or, within
// the verifier's tolerance, a hair above) v_max, which the validity checker would refuse; the
// optimizer holds the true start state, the search only needs a valid one near it.
Vec4 startVelocity(const PlanningProblem& problem, bool fixedRadius) {
  const DynamicLimits& L = problem.limits;
  Eigen::Vector3d v = problem.startVelocity;
  const double cap = L.maxVel * (1.0 - 1e-9);
  if (v.norm() > cap) v *= cap / v.norm();
  const double rate =
      fixedRadius ? 0.0 : std::clamp(problem.startRadiusRate, -L.maxRadiusRate, L.maxRadiusRate);
  return Vec4(v.x(), v.y(), v.z(), rate);
}

}  // namespace

FrontEndResult OmplSstFrontEnd::plan(const PlanningProblem& problem) {
  FrontEndRun run(problem, name_);
  FrontEndResult& res = run.result();
  // SST's state has no time (it could gain one, its controls carry durations): refused for now.
  if (hasMovingObstacles(problem))
    return run.finish(PlanStatus::DynamicUnsupported,
                      "this planner searches space only, not time; the scene has moving obstacles");
  const ShapeClearance& clr = *problem.collision.clearance;
  const double lo = problem.lowerRadius(), hi = problem.upperRadius();
  const SstContext ctx{problem, clr, BodyExtent::of(clr), lo, hi, hi - lo < 1e-9};
  const Bounds& bounds = problem.scene->bounds;
  auto freeAt = [&](const Vec4& p) {
    return ctx.extent.inside(bounds, p.head<3>(), p[3]) &&
           clr.clearance(p.head<3>(), p[3]) >= problem.safetyMargin;
  };
  const Vec4 startP(problem.startPosition.x(), problem.startPosition.y(), problem.startPosition.z(),
                    std::clamp(problem.startRadius, lo, hi));
  if (!freeAt(startP))
    return run.finish(PlanStatus::StartInCollision,
                      "the start state violates the safety margin or the bounds");
  Vec4 goalP(problem.goalPosition.x(), problem.goalPosition.y(), problem.goalPosition.z(), hi);
  const auto goalRadius = resolveGoalRadius(problem, [&](double r) {
    goalP[3] = r;
    return freeAt(goalP);
  });
  if (!goalRadius)
    return run.finish(PlanStatus::GoalInCollision, "the goal violates the safety margin or the bounds");
  goalP[3] = *goalRadius;

  seedOmpl(problem.seed);
  auto checks = std::make_shared<std::atomic<std::size_t>>(0);
  const oc::SpaceInformationPtr si = makeSpaceInformation(ctx, config_, checks);
  ob::ScopedState<> start(si->getStateSpace());
  write(start.get(), startP, startVelocity(problem, ctx.fixedRadius));
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<NearGoal>(si, goalP, config_.velocityGoalWeight, config_.goalTolerance));
  pdef->setOptimizationObjective(
      std::make_shared<StateRadiusObjective>(si, config_.radiusWeight, problem.robot->maxRadius()));

  auto planner = std::make_shared<LeakFreeSst>(si);
  planner->params().setParams(config_.plannerParams);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(budgetTermination(
      run.remainingBudget(), [checks] { return checks->load(); },
      static_cast<std::size_t>(config_.maxStateChecks)));
  // Validity evaluations, as for the geometric front-ends (PlannerData copies are costly).
  res.stats.expandedNodes = *checks;
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution())
    return run.fail(std::string("OMPL SST: ") + status.asString());

  double t = 0.0, length = 0.0, effort = 0.0;
  appendPathWaypoints(*pdef->getSolutionPath()->as<oc::PathControl>(), config_.outputDt, res, length, effort);
  if (!connectToGoal(ctx, config_, goalP, res, length, effort, t)) {
    res.waypoints.clear();
    return run.finish(PlanStatus::NoPath,
                      "OMPL SST reached the goal region but no feasible connection to the goal at rest");
  }
  res.stats.cost = effort + config_.wTime * t;
  res.stats.pathLength = length;
  return run.finish(PlanStatus::Success, "");
}

}  // namespace morphplan
