// Scene saving: hand-written YAML (fixed key order, shortest round-trip numbers) so the same
// scene always gives the same bytes, and the octree as a .bt beside it.
#include <octomap/OcTree.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/dynamic_obstacle_yaml.h"
#include "core/errors.h"
#include "core/scene.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;

// Shortest decimal that reads back as the same double ("0.1", not "0.10000000000000001").

std::string vec(const Eigen::Vector3d& v) {
  return "[" + shortestDecimal(v.x()) + ", " + shortestDecimal(v.y()) + ", " + shortestDecimal(v.z()) + "]";
}

bool plainName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return s.front() != '.' && s.front() != '-';
}

std::string quoted(const std::string& s) {
  if (plainName(s)) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string gapYaml(const Primitive::Gap& g) {
  std::ostringstream os;
  const bool cross = g.shape == Primitive::Gap::Shape::Cross;
  os << "{shape: " << (cross ? "cross" : "rectangle") << ", centre: " << vec(g.centre)
     << ", width: " << shortestDecimal(g.width) << ", height: " << shortestDecimal(g.height);
  if (cross)
    os << ", arm_width: " << shortestDecimal(g.armWidth) << ", arm_height: " << shortestDecimal(g.armHeight)
       << ", arm_offset: " << shortestDecimal(g.armOffset);
  os << "}";
  return os.str();
}

std::string primitiveYaml(const Primitive& p) {
  std::ostringstream os;
  switch (p.kind) {
    case Primitive::Kind::Box:
      os << "{type: box, centre: " << vec(p.centre) << ", size: " << vec(p.size) << "}";
      break;
    case Primitive::Kind::Cylinder:
      os << "{type: cylinder, centre: " << vec(p.centre) << ", radius: " << shortestDecimal(p.radius)
         << ", height: " << shortestDecimal(p.height) << "}";
      break;
    case Primitive::Kind::Wall:
      os << "{type: wall, centre: " << vec(p.centre) << ", size: " << vec(p.size);
      if (!p.gaps.empty()) {
        os << ", gaps: [";
        for (std::size_t i = 0; i < p.gaps.size(); ++i) os << (i ? ", " : "") << gapYaml(p.gaps[i]);
        os << "]";
      }
      os << "}";
      break;
  }
  return os.str();
}

void writeAtomically(const fs::path& target, const std::string& content) {
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(target.string(), "cannot write file");
    out << content;
    out.flush();
    if (!out) throw InputError(target.string(), "cannot write file");
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(target.string(), "cannot write file");
  }
}

}  // namespace

std::string shortestDecimal(double x) {
  if (x == 0.0) return "0";  // also folds -0
  char buf[64];
  if (std::abs(x) >= 1e-4 && std::abs(x) < 1e15) {
    for (int decimals = 0; decimals <= 17; ++decimals) {
      std::snprintf(buf, sizeof(buf), "%.*f", decimals, x);
      if (std::strtod(buf, nullptr) == x) return buf;
    }
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

std::string sceneToYaml(const Scene& scene, const std::string& mapFile) {
  std::ostringstream os;
  os << "# morphplan scene (schema: docs/SCENES.md)\n";
  os << "name: " << quoted(scene.name) << "\n";
  os << "map:\n";
  os << "  file: " << quoted(mapFile) << "\n";
  os << "  resolution: " << shortestDecimal(scene.resolution) << "\n";
  if (!scene.primitives.empty()) {
    os << "  # The primitives the map was rasterised from, for the record (the file wins).\n";
    os << "  primitives:\n";
    for (const auto& p : scene.primitives) os << "    - " << primitiveYaml(p) << "\n";
  }
  os << "bounds: {min: " << vec(scene.bounds.min) << ", max: " << vec(scene.bounds.max) << "}\n";
  for (const auto* which : {"start", "goal"}) {
    const auto& e = std::string(which) == "start" ? scene.start : scene.goal;
    if (!e) continue;
    os << which << ": {position: " << vec(e->position);
    if (e->radius) os << ", radius: " << shortestDecimal(*e->radius);
    os << "}\n";
  }
  if (scene.payload) {
    const Payload& p = *scene.payload;
    os << "payload: {shape: " << (p.shape == Payload::Shape::Cylinder ? "cylinder" : "box")
       << ", size: " << vec(p.size) << ", mass_kg: " << shortestDecimal(p.mass)
       << ", offset: " << vec(p.offset) << "}\n";
  }
  if (scene.graspRadius) os << "grasp_radius_m: " << shortestDecimal(*scene.graspRadius) << "\n";
  os << dynamicObstaclesYaml(scene.dynamicObstacles);
  return os.str();
}

void saveScene(const Scene& scene, const std::string& yamlPath) {
  if (!plainName(scene.name))
    throw InputError(yamlPath, "scene name '" + scene.name + "' is not usable as a file name");
  const fs::path yaml(yamlPath);
  const fs::path dir = yaml.has_parent_path() ? yaml.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(yamlPath, "directory does not exist");
  std::shared_ptr<octomap::OcTree> tree = scene.octree;
  if (!tree) tree = rasterisePrimitives(scene.primitives, scene.bounds, scene.resolution);
  // The header OctoMap's writeBinaryConst writes, followed by the header-only data writer
  // (the library's own writer prints debug output on stderr).
  std::ostringstream bt;
  bt << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as it "
        "is!)\n#\n";
  bt << "id " << tree->getTreeType() << "\n";
  bt << "size " << tree->size() << "\n";
  bt << "res " << shortestDecimal(tree->getResolution()) << "\n";
  bt << "data\n";
  tree->writeBinaryData(bt);
  writeAtomically(dir / (scene.name + ".bt"), bt.str());
  writeAtomically(yaml, sceneToYaml(scene, scene.name + ".bt"));
}

}  // namespace morphplan
