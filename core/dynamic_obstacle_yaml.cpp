#include "core/dynamic_obstacle_yaml.h"

#include <cctype>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/params.h"
#include "core/scene.h"

namespace morphplan {
namespace {

const char* const kMotionKeys[] = {"constant_velocity", "waypoints", "bounce"};

Eigen::Vector3d requiredVector(const Params& p, const std::string& key) {
  if (!p.has(key)) throw InputError(p.context() + "." + key, "is required");
  return p.getVector3(key, Eigen::Vector3d::Zero());
}

double requiredPositive(const Params& p, const std::string& key) {
  if (!p.has(key)) throw InputError(p.context() + "." + key, "is required");
  return p.getPositive(key, 1.0);
}

// Names go into logs, CSV rows and the saved YAML unquoted, so they stay plain.
bool plainName(const std::string& s) {
  if (s.empty() || s.front() == '-' || s.front() == '.') return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

void parseShape(const Params& p, DynamicObstacle& o) {
  if (!p.has("shape")) throw InputError(p.context() + ".shape", "is required (sphere, box or cylinder)");
  o.shape = parseDynamicObstacleShape(p.getString("shape", "sphere"), p.context() + ".shape");
  if (o.shape == DynamicObstacle::Shape::Box) {
    o.size = requiredVector(p, "size_m");
    if (!(o.size.array() > 0.0).all()) throw InputError(p.context() + ".size_m", "sizes must be > 0");
    return;
  }
  o.radius = requiredPositive(p, "radius_m");
  if (o.shape == DynamicObstacle::Shape::Cylinder) o.height = requiredPositive(p, "height_m");
}

void parseWaypoints(const YAML::Node& list, const std::string& context, ObstacleMotion& m) {
  if (!list.IsSequence() || list.size() == 0)
    throw InputError(context, "expected a non-empty list of {t_s, position}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    Params w(list[i], context + "[" + std::to_string(i) + "]");
    if (!w.has("t_s")) throw InputError(w.context() + ".t_s", "is required");
    const double t = w.getDouble("t_s", 0.0);
    if (i > 0 && !(t > m.times.back()))
      throw InputError(w.context() + ".t_s", "times must strictly increase");
    m.times.push_back(t);
    m.points.push_back(requiredVector(w, "position"));
    w.finish();
  }
}

ObstacleMotion parseMotion(const Params& parent) {
  if (!parent.has("motion")) throw InputError(parent.context() + ".motion", "is required");
  Params p = parent.child("motion");
  std::vector<std::string> given;
  for (const char* key : kMotionKeys)
    if (p.has(key)) given.push_back(key);
  if (given.size() != 1) {
    std::string what = given.empty() ? "needs exactly one of constant_velocity, waypoints, bounce"
                                     : "has both " + given[0] + " and " + given[1] + "; give exactly one";
    throw InputError(p.context(), what);
  }
  ObstacleMotion m;
  if (given[0] == "waypoints") {
    m.kind = ObstacleMotion::Kind::Waypoints;
    parseWaypoints(p.raw("waypoints"), p.context() + ".waypoints", m);
  } else {
    Params law = p.child(given[0]);
    m.kind = given[0] == "bounce" ? ObstacleMotion::Kind::Bounce : ObstacleMotion::Kind::ConstantVelocity;
    m.start = requiredVector(law, "start");
    m.velocity = requiredVector(law, "velocity_mps");
    if (m.kind == ObstacleMotion::Kind::Bounce) {
      m.boxMin = requiredVector(law, "box_min");
      m.boxMax = requiredVector(law, "box_max");
    }
    law.finish();
  }
  p.finish();
  return m;
}

DynamicObstacle parseOne(const YAML::Node& node, const std::string& context, std::size_t index) {
  Params p(node, context);
  DynamicObstacle o;
  o.name = "obstacle_" + std::to_string(index);
  if (p.has("name")) {
    o.name = p.getString("name", o.name);
    if (!plainName(o.name))
      throw InputError(context + ".name", "'" + o.name + "' must be letters, digits, '_', '-' or '.'");
  }
  parseShape(p, o);
  o.motion = parseMotion(p);
  p.finish();
  o.validate(context);
  return o;
}

std::string vec(const Eigen::Vector3d& v) {
  return "[" + shortestDecimal(v.x()) + ", " + shortestDecimal(v.y()) + ", " + shortestDecimal(v.z()) + "]";
}

std::string motionYaml(const ObstacleMotion& m) {
  std::ostringstream os;
  os << "{" << obstacleMotionName(m.kind) << ": ";
  if (m.kind == ObstacleMotion::Kind::Waypoints) {
    os << "[";
    for (std::size_t i = 0; i < m.times.size(); ++i)
      os << (i ? ", " : "") << "{t_s: " << shortestDecimal(m.times[i]) << ", position: " << vec(m.points[i])
         << "}";
    os << "]";
  } else {
    os << "{start: " << vec(m.start) << ", velocity_mps: " << vec(m.velocity);
    if (m.kind == ObstacleMotion::Kind::Bounce)
      os << ", box_min: " << vec(m.boxMin) << ", box_max: " << vec(m.boxMax);
    os << "}";
  }
  os << "}";
  return os.str();
}

}  // namespace

std::string dynamicObstacleShapeName(DynamicObstacle::Shape shape) {
  switch (shape) {
    case DynamicObstacle::Shape::Box: return "box";
    case DynamicObstacle::Shape::Cylinder: return "cylinder";
    case DynamicObstacle::Shape::Sphere: return "sphere";
  }
  return "sphere";
}

std::string obstacleMotionName(ObstacleMotion::Kind kind) {
  switch (kind) {
    case ObstacleMotion::Kind::ConstantVelocity: return "constant_velocity";
    case ObstacleMotion::Kind::Waypoints: return "waypoints";
    case ObstacleMotion::Kind::Bounce: return "bounce";
  }
  return "constant_velocity";
}

std::vector<DynamicObstacle> parseDynamicObstacles(const YAML::Node& list, const std::string& context) {
  std::vector<DynamicObstacle> out;
  if (!list || list.IsNull()) return out;
  if (!list.IsSequence()) throw InputError(context, "expected a list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = context + "[" + std::to_string(i) + "]";
    out.push_back(parseOne(list[i], where, i));
    if (!names.insert(out.back().name).second)
      throw InputError(where + ".name", "'" + out.back().name + "' is already used");
  }
  return out;
}

std::string dynamicObstaclesYaml(const std::vector<DynamicObstacle>& obstacles) {
  if (obstacles.empty()) return "";
  std::ostringstream os;
  os << "dynamic_obstacles:\n";
  for (const auto& o : obstacles) {
    os << "  - name: " << o.name << "\n";
    os << "    shape: " << dynamicObstacleShapeName(o.shape) << "\n";
    if (o.shape == DynamicObstacle::Shape::Box) {
      os << "    size_m: " << vec(o.size) << "\n";
    } else {
      os << "    radius_m: " << shortestDecimal(o.radius) << "\n";
      if (o.shape == DynamicObstacle::Shape::Cylinder)
        os << "    height_m: " << shortestDecimal(o.height) << "\n";
    }
    os << "    motion: " << motionYaml(o.motion) << "\n";
  }
  return os.str();
}

}  // namespace morphplan
