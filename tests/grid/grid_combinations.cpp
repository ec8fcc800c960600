#include "tests/grid/grid_combinations.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>

#include "core/scene_generator.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/planning_query.h"
#include "tests/factory/files.h"
#include "tests/factory/presets.h"

namespace morphplan::test {

namespace {

const YAML::Node& settings() {
  static const YAML::Node node = YAML::LoadFile(gridFile("grid_settings.yaml"));
  return node;
}

/** The block `settings()[section][name]`, or an empty map. */
YAML::Node paramsFor(const char* section, const std::string& name) {
  const YAML::Node block = settings()[section];
  if (block && block[name]) return YAML::Clone(block[name]);
  return YAML::Node(YAML::NodeType::Map);
}

}  // namespace

std::string GridCombination::key() const {
  return frontend + "/" + optimizer + "/" + scene + "/" + mode;
}

std::string GridCombination::testName() const {
  return frontend + "__" + optimizer + "__" + scene + "__" + mode;
}

void PrintTo(const GridCombination& combination, std::ostream* os) {
  *os << combination.key();
}

const PluginRegistry& gridRegistry() {
  static const PluginRegistry registry = makeBuiltinRegistry();
  return registry;
}

std::vector<GridCombination> registeredCombinations() {
  std::vector<GridCombination> out;
  const RadiusMode modes[] = {RadiusMode::Adaptive, RadiusMode::MaxSize, RadiusMode::MinSize,
                              RadiusMode::Fixed};
  for (const std::string& fe : gridRegistry().frontEndNames())
    for (const std::string& opt : gridRegistry().optimizerNames())
      for (const std::string& scene : scenePresetNames())
        for (RadiusMode mode : modes) out.push_back({fe, opt, scene, toString(mode)});
  return out;
}

std::string gridFile(const std::string& name) {
  return sourcePath("tests/grid/" + name);
}

PipelineConfig gridPipeline(const GridCombination& c) {
  YAML::Node p = YAML::Clone(settings()["pipeline"]);
  p["name"] = "grid_" + c.testName();
  if (const YAML::Node overrides = settings()["scene_pipeline"][c.scene])
    for (const auto& kv : overrides) p[kv.first.as<std::string>()] = YAML::Clone(kv.second);
  p["mode"] = c.mode;
  if (c.mode == toString(RadiusMode::Fixed)) {
    const ScenePtr scene = presetScene(c.scene);
    p["fixed_radius_m"] =
        scene->graspRadius ? *scene->graspRadius : settings()["fixed_radius_m"].as<double>();
  }
  p["frontend"]["type"] = c.frontend;
  p["frontend"]["params"] = paramsFor("frontend_params", c.frontend);
  p["optimizer"]["type"] = c.optimizer;
  p["optimizer"]["params"] = paramsFor("optimizer_params", c.optimizer);
  // loadPipeline reads files: the combination's pipeline is written where a reader can find it.
  static std::once_flag made;
  static std::string dir;
  std::call_once(made, [] { dir = scratchDir("plan_grid"); });
  const std::string path = dir + "/" + c.testName() + ".yaml";
  {
    std::ofstream f(path, std::ios::trunc);
    f << YAML::Dump(p) << "\n";
  }
  return loadPipeline(path);
}

const PlanningProblem& gridProblem(const GridCombination& c, const PipelineConfig& pipeline) {
  static std::mutex mutex;
  static std::map<std::string, PlanningProblem> perScene, perMode;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string key = c.scene + "/" + c.mode;
  auto it = perMode.find(key);
  if (it != perMode.end()) return it->second;
  // The collision models (distance field, clearance, FCL octree: seconds for the 0.02 m
  // grasp_transport scene) depend on the scene and the body only, so they are built once per
  // scene; the mode's fields are then set as makePlanningProblem sets them.
  auto base = perScene.find(c.scene);
  if (base == perScene.end()) {
    QueryOverrides o;
    o.seed = settings()["seed"].as<std::uint64_t>();
    base =
        perScene.emplace(c.scene, makePlanningProblem(presetScene(c.scene), testRobot(), pipeline, o)).first;
  }
  PlanningProblem p = base->second;
  p.radiusMode = pipeline.radiusMode;
  p.fixedRadius = pipeline.fixedRadius;
  const double lo = p.lowerRadius(), hi = p.upperRadius();
  const auto endpointRadius = [&](const std::optional<EndpointState>& e) {
    return std::min(hi, std::max(lo, e && e->radius ? *e->radius : hi));
  };
  p.startRadius = endpointRadius(p.scene->start);
  p.goalRadius = endpointRadius(p.scene->goal);
  return perMode.emplace(key, p).first->second;
}

}  // namespace morphplan::test
