// `morphplan scene generate` and `morphplan scene info`.
#include "core/scene.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/command.h"
#include "core/decimal_text.h"
#include "core/dynamic_obstacle_yaml.h"
#include "core/errors.h"
#include "core/scene_generator.h"

namespace morphplan::app {
namespace {

namespace fs = std::filesystem;

std::string num(double x) {
  return shortestDecimal(x);
}

std::string csv(const Eigen::Vector3d& v) {
  return num(v.x()) + "," + num(v.y()) + "," + num(v.z());
}

/** Bounds and positions to the map's precision (decimalAtResolution). */
std::string gridCsv(const Eigen::Vector3d& v, double resolution) {
  return decimalAtResolution(v.x(), resolution) + "," + decimalAtResolution(v.y(), resolution) + "," +
         decimalAtResolution(v.z(), resolution);
}

int runGenerate(const std::string& preset, const std::string& seedText, const std::string& out, double length,
                bool haveLength) {
  bool known = false;
  std::string list;
  for (const auto& n : scenePresetNames()) {
    known = known || n == preset;
    list += (list.empty() ? "" : ", ") + n;
  }
  if (!known) throw InputError("--preset", "unknown preset '" + preset + "' (known: " + list + ")");
  const std::uint64_t seed = parseSeed(seedText, "--seed");
  SceneGeneratorOptions options;
  if (haveLength) {
    if (preset == "grasp_transport") throw InputError("--length", "grasp_transport has a fixed size");
    options.length = length;
  }
  Scene scene;
  try {
    scene = generateScene(preset, seed, options);
  } catch (const InputError& e) {
    if (e.where() == "length")
      throw InputError("--length", std::string(e.what()).substr(e.where().size() + 2));
    throw;
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!fs::is_directory(out, ec)) throw InputError(out, "cannot create output directory");
  const std::string yaml = (fs::path(out) / (scene.name + ".yaml")).string();
  saveScene(scene, yaml);
  std::cout << yaml << "\n";
  return 0;
}

std::string fieldValue(const Scene& s, const std::string& field, const std::string& file) {
  if (field == "name") return s.name;
  if (field == "resolution") return num(s.resolution);
  if (field == "bounds_min") return gridCsv(s.bounds.min, s.resolution);
  if (field == "bounds_max") return gridCsv(s.bounds.max, s.resolution);
  if (field == "occupied") return std::to_string(s.occupiedLeafCount());
  if (field == "start" || field == "goal") {
    const auto& e = field == "start" ? s.start : s.goal;
    if (!e) throw InputError(file, "has no " + field);
    return gridCsv(e->position, s.resolution);
  }
  throw InputError("--field", "unknown field '" + field + "'");
}

int runInfo(const std::string& file, const std::string& field) {
  const ScenePtr s = loadScene(file);
  if (!field.empty()) {
    std::cout << fieldValue(*s, field, file) << "\n";
    return 0;
  }
  std::ostringstream os;
  os << "name: " << s->name << "\n";
  os << "source: " << s->sourcePath << "\n";
  if (!s->mapPath.empty())
    os << "map: " << s->mapPath << "\n";
  else
    os << "map: rasterised from primitives\n";
  os << "primitives: " << s->primitives.size() << "\n";
  os << "resolution: " << num(s->resolution) << "\n";
  os << "bounds_min: " << gridCsv(s->bounds.min, s->resolution) << "\n";
  os << "bounds_max: " << gridCsv(s->bounds.max, s->resolution) << "\n";
  os << "occupied: " << s->occupiedLeafCount() << "\n";
  for (const char* which : {"start", "goal"}) {
    const auto& e = std::string(which) == "start" ? s->start : s->goal;
    if (!e) {
      os << which << ": none\n";
      continue;
    }
    os << which << ": " << gridCsv(e->position, s->resolution);
    if (e->radius) os << " radius " << num(*e->radius);
    os << "\n";
  }
  if (s->payload) {
    const Payload& p = *s->payload;
    os << "payload: " << (p.shape == Payload::Shape::Cylinder ? "cylinder" : "box") << " size " << csv(p.size)
       << " mass_kg " << num(p.mass) << " offset " << csv(p.offset) << "\n";
  } else {
    os << "payload: none\n";
  }
  if (s->graspRadius) os << "grasp_radius_m: " << num(*s->graspRadius) << "\n";
  os << "dynamic_obstacles: " << s->dynamicObstacles.size() << "\n";
  for (const auto& o : s->dynamicObstacles)
    os << "  " << o.name << ": " << dynamicObstacleShapeName(o.shape) << " bounding_radius_m "
       << num(o.boundingRadius()) << " " << obstacleMotionName(o.motion.kind) << " start "
       << csv(o.centreAt(0.0)) << " max_speed_mps " << num(o.maxSpeed()) << "\n";
  std::cout << os.str();
  return 0;
}

CommandRegistrar generateReg(
    {"scene", "generate", "Generate a preset scene (YAML + .bt) into a directory", [](CLI::App& cmd) {
       auto preset = std::make_shared<std::string>();
       auto seed = std::make_shared<std::string>("1");
       auto out = std::make_shared<std::string>();
       auto length = std::make_shared<double>(40.0);
       cmd.add_option("--preset", *preset, "narrow_gaps, grasp_transport or pillars")->required();
       cmd.add_option("--seed", *seed, "Random seed (default 1)");
       cmd.add_option("--out", *out, "Output directory (created if missing)")->required();
       CLI::Option* len = cmd.add_option("--length", *length, "Field length along x, m (default 40)");
       return std::function<int()>(
           [=] { return runGenerate(*preset, *seed, *out, *length, len->count() > 0); });
     }});

CommandRegistrar infoReg({"scene", "info", "Summarise a scene YAML or a .bt/.ot map", [](CLI::App& cmd) {
                            auto file = std::make_shared<std::string>();
                            auto field = std::make_shared<std::string>();
                            cmd.add_option("file", *file, "Scene YAML or .bt/.ot map")->required();
                            cmd.add_option("--field", *field,
                                           "Print one value: name, start, goal, bounds_min, bounds_max, "
                                           "resolution, occupied")
                                ->check(CLI::IsMember({"name", "start", "goal", "bounds_min", "bounds_max",
                                                       "resolution", "occupied"}));
                            return std::function<int()>([=] { return runInfo(*file, *field); });
                          }});

}  // namespace
}  // namespace morphplan::app
