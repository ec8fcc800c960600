#include "pipeline/pipeline_config.h"

#include <filesystem>

#include "core/errors.h"
#include "plugins/api/registry.h"

namespace morphplan {
namespace {

ComponentConfig readComponent(const Params& root, const std::string& key, const std::string& fallbackType) {
  ComponentConfig c;
  if (!root.has(key)) {
    c.type = fallbackType;
    c.params = YAML::Node(YAML::NodeType::Map);
    return c;
  }
  Params block = root.child(key);
  c.type = block.getString("type", fallbackType);
  if (c.type.empty()) throw InputError(block.context() + ".type", "must name a registered type");
  // A missing key is an invalid node that cannot be assigned from: test it first.
  const YAML::Node params = block.raw("params");
  if (params && !params.IsNull() && !params.IsMap())
    throw InputError(block.context() + ".params", "must be a mapping of parameter: value");
  c.params = (params && !params.IsNull()) ? params : YAML::Node(YAML::NodeType::Map);
  block.finish();
  return c;
}

/** The retry keys that lived in optimizer.params before the `retry:` block, and their new names. */
void rejectMovedRetryKeys(const ComponentConfig& optimizer, const std::string& path) {
  const std::pair<const char*, const char*> moved[] = {{"verify_retries", "max_retries"},
                                                       {"retry_weight_factor", "weight_factor"}};
  for (const auto& [oldKey, newKey] : moved)
    if (optimizer.params.IsMap() && optimizer.params[oldKey])
      throw InputError(path + ": optimizer.params." + oldKey,
                       std::string("moved to the pipeline's retry block: write `retry: {") + newKey +
                           ": ...}` at the top level (see README, Migration)");
}

}  // namespace

RetryPolicy RetryPolicy::fromParams(const Params& block) {
  RetryPolicy r;
  r.maxRetries = block.getInt("max_retries", r.maxRetries, 0, 10);
  r.weightFactor = block.getPositive("weight_factor", r.weightFactor);
  if (r.weightFactor < 1.0)
    throw InputError(block.context() + ".weight_factor", "must be >= 1 (a retry raises the penalty weights)");
  r.widenMarginOnCollision = block.getBool("widen_margin_on_collision", r.widenMarginOnCollision);
  r.pinOnCollision = block.getBool("pin_on_collision", r.pinOnCollision);
  r.refineCapRings = block.getInt("refine_cap_rings", r.refineCapRings, 0, 8);
  block.finish();
  return r;
}

PipelineConfig loadPipeline(const std::string& path) {
  const YAML::Node node = loadYamlFile(path);
  Params root(node, path);
  PipelineConfig cfg;
  cfg.path = path;
  cfg.name = root.getString("name", std::filesystem::path(path).stem().string());

  if (const YAML::Node libs = root.raw("plugin_libraries"); libs && !libs.IsNull()) {
    if (!libs.IsSequence()) throw InputError(path + ": plugin_libraries", "expected a list of paths");
    const auto base = std::filesystem::path(path).parent_path();
    for (const auto& l : libs) {
      if (!l.IsScalar()) throw InputError(path + ": plugin_libraries", "expected a list of paths");
      std::filesystem::path p(l.as<std::string>());
      if (p.is_relative() && !std::filesystem::exists(p)) p = base / p;
      cfg.pluginLibraries.push_back(p.string());
    }
  }

  cfg.radiusMode = parseRadiusMode(root.getString("mode", "adaptive"), path + ": mode");
  cfg.fixedRadius = root.getPositive("fixed_radius_m", cfg.fixedRadius);

  Params limits = root.child("limits");
  cfg.limits.maxVel = limits.getPositive("max_vel", cfg.limits.maxVel);
  cfg.limits.maxAcc = limits.getPositive("max_acc", cfg.limits.maxAcc);
  cfg.limits.maxRadiusRate = limits.getPositive("max_radius_rate", cfg.limits.maxRadiusRate);
  cfg.limits.maxRadiusAcc = limits.getPositive("max_radius_acc", cfg.limits.maxRadiusAcc);
  limits.finish();

  cfg.safetyMargin = root.getPositive("safety_margin_m", cfg.safetyMargin, true);
  cfg.fieldMaxDistance = root.getPositive("field_max_distance_m", cfg.fieldMaxDistance);
  cfg.fieldMethod = root.getChoice("field_method", "separable", {"separable", "dynamic_edt3d"}) == "separable"
                        ? EdtMethod::Separable
                        : EdtMethod::DynamicEdt3d;

  Params body = root.child("body");
  cfg.sampling.nTheta = body.getInt("n_theta", cfg.sampling.nTheta, 3, 720);
  cfg.sampling.nL = body.getInt("n_l", cfg.sampling.nL, 1, 100);
  cfg.sampling.capRings = body.getInt("cap_rings", cfg.sampling.capRings, 0, 100);
  cfg.sampling.payloadSpacing = body.getPositive("payload_spacing_m", cfg.sampling.payloadSpacing);
  cfg.usePayload = body.getBool("payload", false);
  if (body.has("payload_shape") || body.has("payload_size_m") || body.has("payload_mass_kg") ||
      body.has("payload_offset_m")) {
    Payload p;
    p.shape = parsePayloadShape(body.getString("payload_shape", "box"), body.context() + ".payload_shape");
    p.size = body.getVector3("payload_size_m", p.size);
    p.mass = body.getPositive("payload_mass_kg", p.mass);
    p.offset = body.getVector3("payload_offset_m", p.offset);
    p.validate(body.context());
    cfg.payload = p;
  }
  body.finish();

  Params budgets = root.child("time_budget_s");
  cfg.frontendTimeBudgetS = budgets.getPositive("frontend", cfg.frontendTimeBudgetS);
  cfg.optimizerTimeBudgetS = budgets.getPositive("optimizer", cfg.optimizerTimeBudgetS);
  cfg.totalTimeBudgetS = budgets.getPositive("total", cfg.totalTimeBudgetS);
  budgets.finish();

  cfg.frontend = readComponent(root, "frontend", "kinodynamic_astar");
  cfg.optimizer = readComponent(root, "optimizer", "minco_shape_adaptive");
  cfg.controller = readComponent(root, "controller", "nmpc_enhanced");
  rejectMovedRetryKeys(cfg.optimizer, path);
  cfg.retry = RetryPolicy::fromParams(root.child("retry"));
  root.finish();
  return cfg;
}

void loadPipelinePlugins(const PipelineConfig& pipeline, PluginRegistry& registry) {
  for (const auto& lib : pipeline.pluginLibraries) registry.loadLibrary(lib);
}

}  // namespace morphplan
