#include "pipeline/plan_pipeline.h"

#include <chrono>
#include <cmath>
#include <iostream>

#include "core/errors.h"

namespace morphplan {

using Clock = std::chrono::steady_clock;

/** Outward rounding of the trilinear field at an obstacle corner, in voxels. */
constexpr double kCornerRounding = 0.62;

nlohmann::json yamlToJson(const YAML::Node& node) {
  if (!node || node.IsNull()) return nullptr;
  if (node.IsMap()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& kv : node) out[kv.first.as<std::string>()] = yamlToJson(kv.second);
    return out;
  }
  if (node.IsSequence()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : node) out.push_back(yamlToJson(item));
    return out;
  }
  const std::string text = node.Scalar();
  if (text == "true" || text == "false") return text == "true";
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size() && std::isfinite(x)) {
      if (text.find_first_of(".eE") == std::string::npos) return static_cast<long long>(x);
      return x;
    }
  } catch (const std::exception&) {
  }
  return text;
}

MetricOptions metricOptionsFor(const PipelineConfig& pipeline) {
  MetricOptions m;
  // Read without key tracking: the optimizer factory owns and validates these keys.
  const YAML::Node& p = pipeline.optimizer.params;
  auto read = [&](const char* key, double& value) {
    if (p && p.IsMap() && p[key] && p[key].IsScalar()) {
      try {
        value = p[key].as<double>();
      } catch (const YAML::Exception&) {
      }
    }
  };
  read("sorr_weight", m.sorrWeight);
  read("time_weight", m.timeWeight);
  read("yaw", m.yaw);
  return m;
}

namespace {

nlohmann::json pipelineJson(const PipelineConfig& cfg, const std::string& frontendType,
                            const YAML::Node& frontendParams) {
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
  j["frontend"] = {{"type", frontendType}, {"params", yamlToJson(frontendParams)}};
  j["optimizer"] = {{"type", cfg.optimizer.type}, {"params", yamlToJson(cfg.optimizer.params)}};
  return j;
}

}  // namespace

PlanRunResult runPlanPipeline(const PlanningProblem& problem, const PipelineConfig& cfg,
                              const PluginRegistry& registry, const PlanRunOptions& options) {
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  PlanRunResult run;
  PlanRecord& rec = run.record;

  const std::string feType = options.frontendType.value_or(cfg.frontend.type);
  const YAML::Node feParams =
      feType == cfg.frontend.type ? cfg.frontend.params : YAML::Node(YAML::NodeType::Map);
  rec.pipeline = pipelineJson(cfg, feType, feParams);
  rec.seed = problem.seed;
  if (problem.scene) {
    rec.scenePath = problem.scene->sourcePath;
    rec.sceneName = problem.scene->name;
    rec.boundsMin = problem.scene->bounds.min;
    rec.boundsMax = problem.scene->bounds.max;
  }
  rec.radiusMode = toString(problem.radiusMode);
  rec.payload = problem.payload;
  const MetricOptions metricOptions = metricOptionsFor(cfg);
  rec.yaw = metricOptions.yaw;

  FrontEndPtr frontEnd = registry.makeFrontEnd(feType, Params(feParams, cfg.path + ": frontend.params"));
  // Built before the search so a bad optimizer block is an input error, not a late failure.
  const Params optParams(cfg.optimizer.params, cfg.path + ": optimizer.params");
  TrajectoryOptimizerPtr optimizer = registry.makeOptimizer(cfg.optimizer.type, optParams);

  PlanningProblem feProblem = problem;
  feProblem.timeBudgetS = std::min(problem.timeBudgetS, cfg.totalTimeBudgetS);
  if (options.verbose) std::cerr << "front-end " << feType << " ...\n";
  rec.frontend = frontEnd->plan(feProblem);
  rec.frontend.frontend = rec.frontend.frontend.empty() ? feType : rec.frontend.frontend;
  rec.metrics["frontend_time_s"] = rec.frontend.stats.wallTimeS;
  if (options.verbose)
    std::cerr << "front-end: " << toString(rec.frontend.status) << ", " << rec.frontend.waypoints.size()
              << " waypoints, " << rec.frontend.stats.wallTimeS << " s"
              << (rec.frontend.message.empty() ? "" : ": ") << rec.frontend.message << "\n";
  if (!rec.frontend.success() || options.frontendOnly) {
    rec.status = rec.frontend.status;
    rec.message = rec.frontend.message;
    run.wallTimeS = elapsed();
    return run;
  }

  const Params readOnly(cfg.optimizer.params, cfg.path + ": optimizer.params");
  const int retries = readOnly.getInt("verify_retries", 2, 0, 10);
  const double factor = readOnly.getPositive("retry_weight_factor", 10.0);
  const double baseScale = readOnly.getPositive("penalty_scale", 1.0);
  VerificationOptions vopt = options.verification;
  vopt.yaw = metricOptions.yaw;

  double optimizerTime = 0.0, verifyTime = 0.0;
  bool collided = false;
  for (int attempt = 0; attempt <= retries; ++attempt) {
    const double remaining = cfg.totalTimeBudgetS - elapsed();
    if (attempt > 0 && remaining <= 0.0) break;
    if (attempt > 0) {
      YAML::Node raised = YAML::Clone(cfg.optimizer.params);
      raised["penalty_scale"] = baseScale * std::pow(factor, attempt);
      optimizer = registry.makeOptimizer(cfg.optimizer.type, Params(raised, cfg.path + ": optimizer.params"));
    }
    PlanningProblem optProblem = problem;
    optProblem.timeBudgetS = std::max(1e-3, std::min(cfg.optimizerTimeBudgetS, remaining));
    if (attempt > 0 && collided && problem.collision.field) {
      // The trilinear field rounds convex obstacle edges and corners outwards by up to 0.62
      // voxel (collision/distance_field.h), so a trajectory can keep the margin on the field
      // and still touch a corner; raised weights cannot see that. A retry after a collision
      // therefore also widens the margin by that rounding bound per attempt.
      optProblem.safetyMargin =
          problem.safetyMargin + attempt * kCornerRounding * problem.collision.field->resolution();
    }
    run.optimizer = optimizer->optimize(optProblem, rec.frontend);
    ++run.attempts;
    optimizerTime += run.optimizer.wallTimeS;
    if (options.verbose)
      std::cerr << "optimizer attempt " << attempt + 1 << ": " << toString(run.optimizer.status) << ", "
                << run.optimizer.wallTimeS << " s; " << run.optimizer.message << "\n";
    if (run.optimizer.status != PlanStatus::Success) {
      rec.status = run.optimizer.status;
      rec.message = "optimizer: " + run.optimizer.message;
      // A timeout is the wall-clock safety cap: the plan is `timeout`, and a retry with raised
      // weights would only run into the clock again.
      if (run.optimizer.status == PlanStatus::Timeout) break;
      continue;
    }
    run.verification = verifyTrajectory(problem, run.optimizer.trajectory, vopt);
    verifyTime += run.verification.wallTimeS;
    if (options.verbose)
      std::cerr << "verification: " << (run.verification.passed ? "passed" : run.verification.message) << " ("
                << run.verification.posesChecked << " poses, " << run.verification.fclQueries
                << " FCL queries, " << run.verification.wallTimeS << " s)\n";
    if (run.verification.passed) {
      rec.status = PlanStatus::Success;
      rec.message.clear();
      rec.trajectory = run.optimizer.trajectory;
      break;
    }
    rec.status = PlanStatus::VerificationFailed;
    rec.message = "verification failed: " + run.verification.message;
    collided =
        run.verification.failedCheck == "collision" || run.verification.failedCheck == "payload_collision";
  }
  if (rec.status == PlanStatus::Success) {
    const auto m0 = Clock::now();
    for (const auto& [key, value] : computeTrajectoryMetrics(problem, rec.trajectory, metricOptions))
      rec.metrics[key] = value;
    if (options.verbose)
      std::cerr << "metrics: " << std::chrono::duration<double>(Clock::now() - m0).count() << " s\n";
  }
  rec.metrics["optimizer_time_s"] = optimizerTime;
  rec.metrics["verify_time_s"] = verifyTime;
  run.wallTimeS = elapsed();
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
