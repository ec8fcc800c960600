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

/** Options of `scene generate` beyond the preset and seed; the flags say which were given. */
struct GenerateFlags {
  double length = 40.0;
  bool haveLength = false;
  int movingObstacles = -1;
  double obstacleSpeedMps = 1.0;
};

// A generator's range error under the option's name ("length" -> "--length").
[[noreturn]] void rethrowAsOption(const InputError& e) {
  const std::string what = std::string(e.what()).substr(e.where().size() + 2);
  if (e.where() == "length") throw InputError("--length", what);
  if (e.where() == "movingObstacles") throw InputError("--moving-obstacles", what);
  if (e.where() == "obstacleSpeed") throw InputError("--obstacle-speed", what);
  throw e;
}

int runGenerate(const std::string& preset, const std::string& seedText, const std::string& out,
                const GenerateFlags& flags) {
  bool known = false;
  std::string list;
  std::vector<std::string> names = scenePresetNames();
  for (const auto& n : dynamicScenePresetNames()) names.push_back(n);
  for (const auto& n : names) {
    known = known || n == preset;
    list += (list.empty() ? "" : ", ") + n;
  }
  if (!known) throw InputError("--preset", "unknown preset '" + preset + "' (known: " + list + ")");
  const std::uint64_t seed = parseSeed(seedText, "--seed");
  SceneGeneratorOptions options;
  if (flags.haveLength) {
    if (preset == "grasp_transport" || preset == "crossing")
      throw InputError("--length", preset + " has a fixed size");
    options.length = flags.length;
  }
  options.movingObstacles = flags.movingObstacles;
  options.obstacleSpeedMps = flags.obstacleSpeedMps;
  Scene scene;
  try {
    scene = generateScene(preset, seed, options);
  } catch (const InputError& e) {
    rethrowAsOption(e);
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
       auto flags = std::make_shared<GenerateFlags>();
       cmd.add_option("--preset", *preset, "narrow_gaps, grasp_transport, pillars or crossing")->required();
       cmd.add_option("--seed", *seed, "Random seed (default 1)");
       cmd.add_option("--out", *out, "Output directory (created if missing)")->required();
       CLI::Option* len = cmd.add_option("--length", flags->length, "Field length along x, m (default 40)");
       cmd.add_option(
           "--moving-obstacles", flags->movingObstacles,
           "Moving obstacles crossing the corridor (crossing: default 3; narrow_gaps, pillars: 0)");
       cmd.add_option("--obstacle-speed", flags->obstacleSpeedMps,
                      "Speed of the moving obstacles, m/s (default 1)");
       return std::function<int()>([=] {
         flags->haveLength = len->count() > 0;
         return runGenerate(*preset, *seed, *out, *flags);
       });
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
