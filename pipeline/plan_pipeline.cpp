#include "pipeline/plan_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "collision/distance_field.h"
#include "core/errors.h"
#include "pipeline/attempt_repair.h"
#include "pipeline/frozen_obstacles.h"
#include "pipeline/reachability_precheck.h"
#include "pipeline/run_timings.h"

namespace morphplan {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** The two plugins of a run, built (and so validated) before any search. */
struct Stages {
  std::string frontendType;
  YAML::Node frontendParams;
  FrontEndPtr frontEnd;
  TrajectoryOptimizerPtr optimizer;
};

Stages makeStages(const PipelineConfig& cfg, const PluginRegistry& registry, const PlanRunOptions& options) {
  Stages s;
  s.frontendType = options.frontendType.value_or(cfg.frontend.type);
  // --frontend with another type runs that front-end on its defaults: the pipeline's block is
  // written for its own type.
  s.frontendParams =
      s.frontendType == cfg.frontend.type ? cfg.frontend.params : YAML::Node(YAML::NodeType::Map);
  s.frontEnd =
      registry.makeFrontEnd(s.frontendType, Params(s.frontendParams, cfg.path + ": frontend.params"));
  // Built before the search so a bad optimizer block is an input error, not a late failure.
  s.optimizer = registry.makeOptimizer(cfg.optimizer.type,
                                       Params(cfg.optimizer.params, cfg.path + ": optimizer.params"));
  return s;
}

/** The metrics are taken with the optimizer's own weights, so the reported costs are those of
 *  the objective it minimised. */
MetricOptions metricOptionsFor(const TrajectoryOptimizer& optimizer) {
  const ObjectiveWeights w = optimizer.objectiveWeights();
  MetricOptions m;
  m.sorrWeight = w.sorrWeight;
  m.timeWeight = w.timeWeight;
  m.yaw = w.yaw;
  return m;
}

/** The plan JSON's `pipeline` block: the configuration as run. */
nlohmann::json pipelineJson(const PipelineConfig& cfg, const Stages& stages) {
  nlohmann::json j;
  j["name"] = cfg.name;
  j["path"] = cfg.path;
  j["mode"] = toString(cfg.radiusMode);
  if (cfg.radiusMode == RadiusMode::Fixed) j["fixed_radius_m"] = cfg.fixedRadius;
  j["limits"] = {{"max_vel", cfg.limits.maxVel},
                 {"max_acc", cfg.limits.maxAcc},
                 {"max_radius_rate", cfg.limits.maxRadiusRate},
                 {"max_radius_acc", cfg.limits.maxRadiusAcc}};
  j["safety_margin_m"] = cfg.safetyMargin;
  j["payload"] = cfg.usePayload;
  j["time_budget_s"] = {{"frontend", cfg.frontendTimeBudgetS},
                        {"optimizer", cfg.optimizerTimeBudgetS},
                        {"total", cfg.totalTimeBudgetS}};
  j["retry"] = {{"max_retries", cfg.retry.maxRetries},
                {"weight_factor", cfg.retry.weightFactor},
                {"widen_margin_on_collision", cfg.retry.widenMarginOnCollision},
                {"pin_on_collision", cfg.retry.pinOnCollision},
                {"refine_cap_rings", cfg.retry.refineCapRings}};
  j["frontend"] = {{"type", stages.frontendType}, {"params", yamlToJson(stages.frontendParams)}};
  j["optimizer"] = {{"type", cfg.optimizer.type}, {"params", yamlToJson(cfg.optimizer.params)}};
  return j;
}

/** Fills what the record knows before planning: configuration, query and scene. */
void startRecord(PlanRecord& rec, const PlanningProblem& problem, const PipelineConfig& cfg,
                 const Stages& stages, const PlanRunOptions& options, double yaw) {
  rec.pipeline = pipelineJson(cfg, stages);
  rec.seed = problem.seed;
  if (problem.scene) {
    rec.scenePath = problem.scene->sourcePath;
    rec.sceneName = problem.scene->name;
    rec.boundsMin = problem.scene->bounds.min;
    rec.boundsMax = problem.scene->bounds.max;
  }
  rec.start = PlanEndpoint{problem.startPosition, problem.startRadius};
  rec.goal = PlanEndpoint{problem.goalPosition, problem.goalRadius};
  rec.radiusMode = toString(problem.radiusMode);
  rec.payload = problem.payload;
  rec.yaw = yaw;
  rec.frontendOnly = options.frontendOnly;
  if (options.ignoreDynamicObstacles) rec.pipeline["ignore_dynamic_obstacles"] = true;
}

/** The problem the ignore-motion baseline plans on: the moving obstacles frozen at the start
 *  into the static map, the collision models rebuilt for it. */
PlanningProblem frozenProblem(const PlanningProblem& problem, const PipelineConfig& cfg) {
  PlanningProblem p = problem;
  if (!problem.scene || problem.scene->dynamicObstacles.empty()) return p;
  p.scene = freezeDynamicObstacles(problem.scene, problem.startTimeS);
  BodyShape shape;
  if (problem.collision.checker) shape = problem.collision.checker->shape();
  p.collision =
      buildCollisionModels(*p.scene, shape, problem.sampling, cfg.fieldMaxDistance, cfg.fieldMethod);
  return p;
}

/** Reachability pre-check (issue #13 item 4), for every front-end and --frontend-only too: a
 *  query proven unreachable ends as `unreachable` before any search; false when it does. */
bool passReachabilityPrecheck(PlanRecord& rec, const std::string& frontendType,
                              const PlanningProblem& problem, const PlanRunOptions& options) {
  if (!options.reachabilityCheck) return true;
  const ReachabilityPrecheck check = runReachabilityPrecheck(problem, options.verification.radiusTolerance);
  rec.metrics["reachability_time_s"] = check.wallTimeS;
  if (options.verbose)
    std::cerr << "reachability: " << (check.reachable ? "reachable" : check.message) << ", "
              << check.wallTimeS << " s\n";
  if (check.reachable) return true;
  rec.status = rec.frontend.status = PlanStatus::Unreachable;
  rec.message = rec.frontend.message = check.message;
  rec.frontend.frontend = frontendType;
  rec.metrics["frontend_time_s"] = 0.0;
  return false;
}

/** Runs the front-end into the record; false when the run ends here (failure or --frontend-only). */
bool runFrontEnd(PlanRecord& rec, FrontEnd& frontEnd, const std::string& type, const PlanningProblem& problem,
                 const PipelineConfig& cfg, const PlanRunOptions& options) {
  if (problem.scene && !problem.scene->dynamicObstacles.empty() && !frontEnd.handlesMovingObstacles()) {
    rec.status = rec.frontend.status = PlanStatus::DynamicUnsupported;
    rec.message = rec.frontend.message = "front-end " + type +
                                         " does not handle moving obstacles and the scene has " +
                                         std::to_string(problem.scene->dynamicObstacles.size());
    rec.frontend.frontend = type;
    rec.metrics["frontend_time_s"] = 0.0;
    return false;
  }
  PlanningProblem feProblem = problem;
  feProblem.timeBudgetS = std::min(problem.timeBudgetS, cfg.totalTimeBudgetS);
  if (options.verbose) std::cerr << "front-end " << type << " ...\n";
  rec.frontend = frontEnd.plan(feProblem);
  rec.frontend.frontend = rec.frontend.frontend.empty() ? type : rec.frontend.frontend;
  rec.metrics["frontend_time_s"] = rec.frontend.stats.wallTimeS;
  if (options.verbose)
    std::cerr << "front-end: " << toString(rec.frontend.status) << ", " << rec.frontend.waypoints.size()
              << " waypoints, " << rec.frontend.stats.wallTimeS << " s"
              << (rec.frontend.message.empty() ? "" : ": ") << rec.frontend.message << "\n";
  if (rec.frontend.success() && !options.frontendOnly) return true;
  rec.status = rec.frontend.status;
  rec.message = rec.frontend.message;
  return false;
}

/** The problem of optimizer attempt `attempt` (0 = first): what is left of the total budget
 *  and, after a collision, the safety margin widened (RetryPolicy::widenMarginOnCollision). */
PlanningProblem attemptProblem(const PlanningProblem& problem, const PipelineConfig& cfg, int attempt,
                               double remainingS, bool widenMargin) {
  PlanningProblem p = problem;
  p.timeBudgetS = std::max(1e-3, std::min(cfg.optimizerTimeBudgetS, remainingS));
  if (widenMargin)
    p.safetyMargin =
        problem.safetyMargin + attempt * kCornerRoundingVoxels * problem.collision.field->resolution();
  return p;
}

/** Optimizer and verifier attempts under the retry policy; fills run and its record's status. */
class AttemptLoop {
 public:
  /** `problem` is what the optimizer plans on, `truth` what the verifier checks against (the
   *  same but for the ignore-motion baseline); `frontEnd` plans again after a model refinement. */
  AttemptLoop(PlanRunResult& run, const PlanningProblem& problem, const PlanningProblem& truth,
              const PipelineConfig& cfg, const PlanRunOptions& options, Clock::time_point t0, double yaw,
              FrontEnd& frontEnd)
      : run_(run),
        planning_(problem),
        truth_(truth),
        cfg_(cfg),
        options_(options),
        t0_(t0),
        frontEnd_(frontEnd) {
    verification_ = options.verification;
    verification_.yaw = yaw;
  }

  /** Runs attempts until one verifies, the retries or the total budget are spent, or a
   *  timeout ends the run. */
  void run(TrajectoryOptimizer& base) {
    const RetryPolicy& retry = cfg_.retry;
    bool collided = false;
    for (int attempt = 0; attempt <= retry.maxRetries; ++attempt) {
      const double remaining = cfg_.totalTimeBudgetS - secondsSince(t0_);
      if (attempt > 0 && remaining <= 0.0) break;
      // k counts the retries on the current model: after a refinement the problem is new, so
      // its first attempt runs at the base weights again.
      const int k = attempt - modelStart_;
      // Retry k raises the base weights by factor^k in one step, so its weights equal those the
      // configuration would give with penalty_scale * factor^k.
      TrajectoryOptimizerPtr raised =
          k > 0 ? base.withPenaltiesRaised(std::pow(retry.weightFactor, k)) : nullptr;
      const bool widen = k > 0 && collided && retry.widenMarginOnCollision && planning_.collision.field;
      // The repair: pinned to the front-end path at every contact so far (attempt_repair.h), once
      // a contact repeats (within 1 m of an earlier one: the stiffer retry re-converged to it)
      // and always on the last retry; a first retry is the unpinned stiffer one, which keeps
      // the trajectories (and costs) of plans it already repairs.
      const bool usePins = k > 0 && !pins_.empty() && (repeated_ || attempt == retry.maxRetries);
      // The pins are the repair: they change the problem at the contacts, so the pinned attempt
      // runs at the base weights and the margin widened by one step at most. Raised weights and
      // a margin widened everywhere by k steps on top of them squeezed the radius out of its
      // range in every narrow gap (Table I seed 5304, adaptive: last retry at 100x weights and a
      // 12 cm wider margin, radius [0.068, 0.215] m for a [0.131, 0.211] m range); without the
      // one step, a pinned max-size trajectory grazed another obstacle (seed 5645).
      TrajectoryOptimizerPtr pinned = usePins ? base.withPins(pins_) : nullptr;
      // An optimizer without a stiffer variant would only repeat itself on an unchanged problem.
      if (k > 0 && !raised && !widen && !pinned) break;
      TrajectoryOptimizer& optimizer = pinned ? *pinned : raised ? *raised : base;
      const PlanningProblem attemptP =
          attemptProblem(planning_, cfg_, pinned ? std::min(k, 1) : k, remaining, widen);
      const Outcome outcome = runAttempt(optimizer, attemptP);
      if (outcome == Outcome::Collided && attempt < retry.maxRetries && refineModel()) {
        collided = false;
        modelStart_ = attempt + 1;
        continue;
      }
      if (outcome == Outcome::Collided && retry.pinOnCollision) {
        for (const Eigen::Vector3d& c : contacts_)
          repeated_ = repeated_ || (c - run_.verification.position).norm() < 1.0;
        contacts_.push_back(run_.verification.position);
        const std::optional<PathPin> pin = pinForCollision(attemptP, run_.record.frontend, run_.verification);
        if (pin) addPin(pins_, *pin);
        if (options_.verbose)
          std::cerr << "repair: "
                    << (pin ? "pin at the front-end path's point nearest the contact"
                            : "no collision-free front-end point near the contact")
                    << ", " << pins_.size() << " pin(s)\n";
      }
      if (outcome == Outcome::Verified || outcome == Outcome::TimedOut) break;
      // An optimizer failure leaves the last verification's verdict standing.
      if (outcome != Outcome::OptimizerFailed) collided = outcome == Outcome::Collided;
    }
  }

  /** Front-end time spent by a refinement's new search, s (0 without one). */
  double refinedFrontEndTimeS() const { return refinedFrontEndTime_; }
  /** Optimizer and verification wall times summed over the attempts, s. */
  double optimizerTimeS() const { return optimizerTime_; }
  double verifyTimeS() const { return verifyTime_; }

 private:
  enum class Outcome { Verified, OptimizerFailed, TimedOut, Collided, OtherCheckFailed };

  /** The model refinement of the repair (attempt_repair.h): after a collision, when the
   *  front-end path itself collides with the exact body, the sampled body model missed the
   *  obstacle, so pins from that path cannot help. Plan again from the front-end on a model with
   *  cap rings; on success the new front-end result replaces the old one (the pins and contacts
   *  of the old path are dropped). Once per run; false when not applicable or the search fails. */
  bool refineModel() {
    const int caps = cfg_.retry.refineCapRings;
    if (refined_ || caps <= planning_.sampling.capRings || !planning_.collision.field) return false;
    const std::optional<Eigen::Vector3d> contact = frontEndPathContact(planning_, run_.record.frontend);
    if (!contact) return false;
    refined_ = true;
    const double remaining = cfg_.totalTimeBudgetS - secondsSince(t0_);
    if (remaining <= 0.0) return false;
    PlanningProblem refined = withRefinedBodyModel(planning_, caps);
    refined.timeBudgetS = std::min(planning_.timeBudgetS, remaining);
    FrontEndResult fe = frontEnd_.plan(refined);
    refinedFrontEndTime_ += fe.stats.wallTimeS;
    if (options_.verbose)
      std::cerr << "repair: the front-end path collides at (" << contact->x() << ", " << contact->y() << ", "
                << contact->z() << "): front-end again with " << caps
                << " cap ring(s): " << toString(fe.status) << ", " << fe.stats.wallTimeS << " s\n";
    if (!fe.success()) return false;
    fe.frontend = fe.frontend.empty() ? run_.record.frontend.frontend : fe.frontend;
    run_.record.frontend = std::move(fe);
    refinedProblem_ = std::move(refined);
    refinedProblem_.timeBudgetS = planning_.timeBudgetS;
    planning_ = refinedProblem_;
    pins_.clear();
    contacts_.clear();
    repeated_ = false;
    return true;
  }

  Outcome runAttempt(TrajectoryOptimizer& optimizer, const PlanningProblem& optProblem) {
    PlanRecord& rec = run_.record;
    run_.optimizer = optimizer.optimize(optProblem, rec.frontend);
    ++rec.attempts;
    optimizerTime_ += run_.optimizer.wallTimeS;
    if (options_.verbose)
      std::cerr << "optimizer attempt " << rec.attempts << ": " << toString(run_.optimizer.status) << ", "
                << run_.optimizer.wallTimeS << " s; " << run_.optimizer.message << "\n";
    if (run_.optimizer.status != PlanStatus::Success) {
      rec.status = run_.optimizer.status;
      rec.message = "optimizer: " + run_.optimizer.message;
      // A timeout is the wall-clock safety cap: the plan is `timeout`, and a retry with raised
      // weights would only run into the clock again.
      return run_.optimizer.status == PlanStatus::Timeout ? Outcome::TimedOut : Outcome::OptimizerFailed;
    }
    return verify();
  }

  Outcome verify() {
    PlanRecord& rec = run_.record;
    run_.verification = verifyTrajectory(truth_, run_.optimizer.trajectory, verification_);
    verifyTime_ += run_.verification.wallTimeS;
    if (options_.verbose)
      std::cerr << "verification: " << (run_.verification.passed ? "passed" : run_.verification.message)
                << " (" << run_.verification.posesChecked << " poses, " << run_.verification.fclQueries
                << " FCL queries, " << run_.verification.wallTimeS << " s)\n";
    if (run_.verification.passed) {
      rec.status = PlanStatus::Success;
      rec.message.clear();
      rec.trajectory = run_.optimizer.trajectory;
      return Outcome::Verified;
    }
    rec.status = PlanStatus::VerificationFailed;
    rec.message = "verification failed: " + run_.verification.message;
    const std::string& check = run_.verification.failedCheck;
    return check == "collision" || check == "payload_collision" || check == "moving_obstacles"
               ? Outcome::Collided
               : Outcome::OtherCheckFailed;
  }

  PlanRunResult& run_;
  /** The problem planned on: the given one, or its refined copy after a model refinement. */
  PlanningProblem planning_;
  PlanningProblem refinedProblem_;
  const PlanningProblem& truth_;
  const PipelineConfig& cfg_;
  const PlanRunOptions& options_;
  Clock::time_point t0_;
  VerificationOptions verification_;
  /** The repair's pins, one per contact so far. */
  std::vector<PathPin> pins_;
  /** Contact positions so far, and whether one repeated within 1 m. */
  std::vector<Eigen::Vector3d> contacts_;
  bool repeated_ = false;
  /** The model refinement ran (it runs once), and the attempt its model started at. */
  bool refined_ = false;
  int modelStart_ = 0;
  FrontEnd& frontEnd_;
  double optimizerTime_ = 0.0, verifyTime_ = 0.0, refinedFrontEndTime_ = 0.0;
};

/** Table I metrics of a verified trajectory into the record. */
void recordMetrics(PlanRecord& rec, const PlanningProblem& problem, const MetricOptions& metricOptions,
                   const PlanRunOptions& options) {
  const auto m0 = Clock::now();
  for (const auto& [key, value] : computeTrajectoryMetrics(problem, rec.trajectory, metricOptions))
    rec.metrics[key] = value;
  if (options.verbose) std::cerr << "metrics: " << secondsSince(m0) << " s\n";
}

}  // namespace

PlanRunResult runPlanPipeline(const PlanningProblem& problem, const PipelineConfig& cfg,
                              const PluginRegistry& registry, const PlanRunOptions& options) {
  const auto t0 = Clock::now();
  PlanRunResult run;
  PlanRecord& rec = run.record;
  Stages stages = makeStages(cfg, registry, options);
  const MetricOptions metricOptions = metricOptionsFor(*stages.optimizer);
  startRecord(rec, problem, cfg, stages, options, metricOptions.yaw);

  const PlanningProblem planned = options.ignoreDynamicObstacles ? frozenProblem(problem, cfg) : problem;
  if (!passReachabilityPrecheck(rec, stages.frontendType, planned, options) ||
      !runFrontEnd(rec, *stages.frontEnd, stages.frontendType, planned, cfg, options)) {
    rec.wallTimeS = secondsSince(t0);
    rec.timings = runTimings(problem, rec);
    return run;
  }
  AttemptLoop attempts(run, planned, problem, cfg, options, t0, metricOptions.yaw, *stages.frontEnd);
  attempts.run(*stages.optimizer);
  if (attempts.refinedFrontEndTimeS() > 0.0)
    rec.metrics["frontend_time_s"] += attempts.refinedFrontEndTimeS();
  if (rec.status == PlanStatus::Success) recordMetrics(rec, problem, metricOptions, options);
  rec.metrics["optimizer_time_s"] = attempts.optimizerTimeS();
  rec.metrics["verify_time_s"] = attempts.verifyTimeS();
  rec.wallTimeS = secondsSince(t0);
  rec.timings = runTimings(problem, rec);
  return run;
}

PlanRunResult runPlanPipeline(ScenePtr scene, RobotModelPtr robot, const PipelineConfig& pipeline,
                              const PluginRegistry& registry, const QueryOverrides& overrides,
                              const PlanRunOptions& options) {
  const PlanningProblem problem =
      makePlanningProblem(std::move(scene), std::move(robot), pipeline, overrides);
  return runPlanPipeline(problem, pipeline, registry, options);
}

}  // namespace morphplan
