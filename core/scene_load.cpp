// Scene loading: a scene YAML (schema in docs/SCENES.md) or a raw .bt/.ot map.
#include <octomap/OcTree.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/dynamic_obstacle_yaml.h"
#include "core/errors.h"
#include "core/params.h"
#include "core/scene.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;

bool hasExtension(const std::string& path, const std::string& ext) {
  std::string e = fs::path(path).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ext;
}

std::string formatVector(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return os.str();
}

Eigen::Vector3d requireVector(const Params& p, const std::string& key) {
  if (!p.has(key)) throw InputError(p.context() + "." + key, "is required");
  return p.getVector3(key, Eigen::Vector3d::Zero());
}

double requirePositive(const Params& p, const std::string& key) {
  if (!p.has(key)) throw InputError(p.context() + "." + key, "is required");
  return p.getPositive(key, 1.0);
}

void requirePositiveVector(const Eigen::Vector3d& v, const std::string& where) {
  if (!(v.array() > 0.0).all()) throw InputError(where, "sizes must be > 0, got " + formatVector(v));
}

Primitive::Gap parseGap(const YAML::Node& node, const std::string& context) {
  Params p(node, context);
  Primitive::Gap g;
  const std::string shape = p.getChoice("shape", "rectangle", {"rectangle", "cross"});
  g.shape = shape == "cross" ? Primitive::Gap::Shape::Cross : Primitive::Gap::Shape::Rectangle;
  g.centre = requireVector(p, "centre");
  g.width = requirePositive(p, "width");
  g.height = requirePositive(p, "height");
  if (g.shape == Primitive::Gap::Shape::Cross) {
    g.armWidth = requirePositive(p, "arm_width");
    g.armHeight = requirePositive(p, "arm_height");
    g.armOffset = p.getDouble("arm_offset", 0.0);
  }
  p.finish();
  return g;
}

Primitive parsePrimitive(const YAML::Node& node, const std::string& context) {
  Params p(node, context);
  if (!p.has("type")) throw InputError(context + ".type", "is required (box, cylinder or wall)");
  const std::string type = p.getChoice("type", "box", {"box", "cylinder", "wall"});
  Primitive prim;
  prim.centre = requireVector(p, "centre");
  if (type == "cylinder") {
    prim.kind = Primitive::Kind::Cylinder;
    prim.radius = requirePositive(p, "radius");
    prim.height = requirePositive(p, "height");
  } else {
    prim.kind = type == "wall" ? Primitive::Kind::Wall : Primitive::Kind::Box;
    prim.size = requireVector(p, "size");
    requirePositiveVector(prim.size, context + ".size");
    if (prim.kind == Primitive::Kind::Wall) {
      const YAML::Node gaps = p.raw("gaps");
      if (gaps && !gaps.IsNull()) {
        if (!gaps.IsSequence()) throw InputError(context + ".gaps", "expected a list");
        for (std::size_t i = 0; i < gaps.size(); ++i)
          prim.gaps.push_back(parseGap(gaps[i], context + ".gaps[" + std::to_string(i) + "]"));
      }
    }
  }
  p.finish();
  return prim;
}

// Nested mappings get the context "<file>: <key>" so messages read "<file>: start.radius: ...".
Params childOf(const Params& top, const std::string& key) {
  return Params(top.raw(key), top.context() + ": " + key);
}

EndpointState parseEndpoint(const Params& parent, const std::string& key) {
  Params p = childOf(parent, key);
  EndpointState e;
  e.position = requireVector(p, "position");
  if (p.has("radius")) e.radius = p.getPositive("radius", 0.2);
  p.finish();
  return e;
}

Payload parsePayload(const Params& parent) {
  Params p = childOf(parent, "payload");
  Payload payload;
  const std::string shape = p.getChoice("shape", "box", {"box", "cylinder"});
  payload.shape = shape == "cylinder" ? Payload::Shape::Cylinder : Payload::Shape::Box;
  payload.size = p.getVector3("size", payload.size);
  requirePositiveVector(payload.size, p.context() + ".size");
  payload.mass = p.getPositive("mass_kg", payload.mass);
  payload.offset = p.getVector3("offset", payload.offset);
  p.finish();
  return payload;
}

Bounds parseBounds(const Params& parent) {
  Params p = childOf(parent, "bounds");
  Bounds b;
  b.min = requireVector(p, "min");
  b.max = requireVector(p, "max");
  p.finish();
  if (!(b.max.array() > b.min.array()).all())
    throw InputError(p.context(), "max must exceed min on every axis, got min " + formatVector(b.min) +
                                      " max " + formatVector(b.max));
  return b;
}

Bounds primitivesBox(const std::vector<Primitive>& prims) {
  Bounds box = primitiveBounds(prims.front());
  for (const auto& p : prims) {
    const Bounds b = primitiveBounds(p);
    box.min = box.min.cwiseMin(b.min);
    box.max = box.max.cwiseMax(b.max);
  }
  return box;
}

Bounds treeBox(const octomap::OcTree& tree) {
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  Bounds b;
  b.min = Eigen::Vector3d(x0, y0, z0);
  b.max = Eigen::Vector3d(x1, y1, z1);
  return b;
}

void requireNotEmpty(const Scene& scene, const std::string& where) {
  if (scene.occupiedLeafCount() == 0) throw InputError(where, "map has no occupied voxels");
}

// A scene's voxel count is bounded so a typo in the resolution cannot exhaust memory.
void requireReasonableGrid(const std::vector<Primitive>& prims, const Bounds& bounds, double res,
                           const std::string& where) {
  double cells = 0.0;
  for (const auto& prim : prims) {
    Bounds b = primitiveBounds(prim);
    b.min = b.min.cwiseMax(bounds.min);
    b.max = b.max.cwiseMin(bounds.max);
    const Eigen::Vector3d n = ((b.max - b.min) / res).cwiseMax(0.0) + Eigen::Vector3d::Ones();
    cells += n.prod();
  }
  if (cells > 5e7)
    throw InputError(where, "resolution too fine for the primitives (over 5e7 voxels to test)");
  if ((bounds.min.cwiseAbs().array() / res >= 32000.0).any() ||
      (bounds.max.cwiseAbs().array() / res >= 32000.0).any())
    throw InputError(where, "bounds too large for the octree at this resolution");
}

// The octree of `map.file` (relative to the scene file), which must be a non-empty .bt or .ot;
// a `map.resolution` given must be the file's.
void loadMapFile(const Params& map, const std::string& path, std::optional<double> resolution, Scene& scene) {
  const std::string file = map.getString("file", "");
  if (file.empty()) throw InputError(map.context() + ".file", "expected a path");
  fs::path mapPath(file);
  if (mapPath.is_relative()) mapPath = fs::path(path).parent_path() / mapPath;
  scene.mapPath = mapPath.lexically_normal().string();
  if (!hasExtension(file, ".bt") && !hasExtension(file, ".ot"))
    throw InputError(map.context() + ".file", "expected a .bt or .ot OctoMap file, got '" + file + "'");
  try {
    scene.octree = readOctreeFile(scene.mapPath, scene.loadTimes, &scene.mapDigest);
    scene.mapDigestTree = scene.octree.get();
    requireNotEmpty(scene, scene.mapPath);
  } catch (const InputError& e) {
    throw InputError(map.context() + ".file", e.what());  // names the scene and the map file
  }
  scene.resolution = scene.octree->getResolution();
  if (resolution && std::abs(*resolution - scene.resolution) > 1e-9) {
    std::ostringstream os;
    os << "is " << *resolution << " but the map file's is " << scene.resolution;
    throw InputError(map.context() + ".resolution", os.str());
  }
}

// `grasp_radius_m`: a finite number > 0.
double parseGraspRadius(const Params& top, const std::string& path) {
  const YAML::Node n = top.raw("grasp_radius_m");
  double r = 0.0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    r = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(path + ": grasp_radius_m", "expected a number");
  }
  if (!std::isfinite(r) || r <= 0.0)
    throw InputError(path + ": grasp_radius_m", "must be a finite number > 0");
  return r;
}

std::shared_ptr<Scene> loadYamlScene(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  if (!root.IsMap()) throw InputError(path, "expected a mapping with name, map, bounds, start, goal");
  Params top(root, path);
  auto scene = std::make_shared<Scene>();
  scene->sourcePath = path;
  scene->name = fs::path(path).stem().string();
  if (top.has("name")) {
    const YAML::Node n = top.raw("name");
    if (!n.IsScalar() || n.as<std::string>().empty())
      throw InputError(path + ": name", "expected a non-empty string");
    scene->name = n.as<std::string>();
  }
  if (!top.has("map")) throw InputError(path + ": map", "is required (file: or primitives:)");
  Params map = childOf(top, "map");
  if (map.has("primitives")) {
    const YAML::Node list = map.raw("primitives");
    if (!list.IsSequence()) throw InputError(map.context() + ".primitives", "expected a list");
    for (std::size_t i = 0; i < list.size(); ++i)
      scene->primitives.push_back(
          parsePrimitive(list[i], map.context() + ".primitives[" + std::to_string(i) + "]"));
  }
  const bool hasResolution = map.has("resolution");
  const double resolution = map.getPositive("resolution", 0.1);
  std::optional<Bounds> bounds;
  if (top.has("bounds")) bounds = parseBounds(top);
  if (map.has("file")) {
    loadMapFile(map, path, hasResolution ? std::optional<double>(resolution) : std::nullopt, *scene);
    scene->bounds = bounds ? *bounds : treeBox(*scene->octree);
  } else {
    if (scene->primitives.empty())
      throw InputError(map.context(), "needs file: or a non-empty primitives: list");
    scene->resolution = resolution;
    scene->bounds = bounds ? *bounds : primitivesBox(scene->primitives);
    requireReasonableGrid(scene->primitives, scene->bounds, resolution, map.context() + ".resolution");
    const auto t0 = std::chrono::steady_clock::now();
    scene->octree = rasterisePrimitives(scene->primitives, scene->bounds, resolution);
    scene->loadTimes.octreeS += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    requireNotEmpty(*scene, map.context() + ".primitives");
  }
  map.finish();
  if (top.has("start")) scene->start = parseEndpoint(top, "start");
  if (top.has("goal")) scene->goal = parseEndpoint(top, "goal");
  if (top.has("payload")) scene->payload = parsePayload(top);
  if (top.has("grasp_radius_m")) scene->graspRadius = parseGraspRadius(top, path);
  if (top.has("dynamic_obstacles"))
    scene->dynamicObstacles =
        parseDynamicObstacles(top.raw("dynamic_obstacles"), path + ": dynamic_obstacles");
  top.finish();
  for (const auto* which : {"start", "goal"}) {
    const auto& e = std::string(which) == "start" ? scene->start : scene->goal;
    if (e && !scene->bounds.contains(e->position))
      throw InputError(path + ": " + which + ".position",
                       formatVector(e->position) + " lies outside the bounds " +
                           formatVector(scene->bounds.min) + " .. " + formatVector(scene->bounds.max));
  }
  return scene;
}

// Everything but the octree build counts as reading: the file checks, parsing, validation.
std::shared_ptr<Scene> loadAnyScene(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "file not found");
  if (fs::is_directory(path, ec))
    throw InputError(path, "is a directory, expected a scene YAML or .bt/.ot map");
  if (hasExtension(path, ".bt") || hasExtension(path, ".ot")) {
    auto scene = std::make_shared<Scene>();
    scene->sourcePath = path;
    scene->mapPath = path;
    scene->name = fs::path(path).stem().string();
    scene->octree = readOctreeFile(path, scene->loadTimes, &scene->mapDigest);
    scene->mapDigestTree = scene->octree.get();
    scene->resolution = scene->octree->getResolution();
    requireNotEmpty(*scene, path);
    scene->bounds = treeBox(*scene->octree);
    return scene;
  }
  try {
    return loadYamlScene(path);
  } catch (const YAML::Exception& e) {
    // yaml-cpp can still throw on odd documents (e.g. a mapping used as a key).
    throw InputError(path, "unusable YAML: " + e.msg);
  }
}

}  // namespace

ScenePtr loadScene(const std::string& path) {
  const auto t0 = std::chrono::steady_clock::now();
  std::shared_ptr<Scene> scene = loadAnyScene(path);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  scene->loadTimes.readS = std::max(0.0, total - scene->loadTimes.octreeS);
  return scene;
}

}  // namespace morphplan
