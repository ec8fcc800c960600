#include "core/plan_record.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace morphplan {

using nlohmann::json;

namespace {

constexpr PlanStatus kStatuses[] = {PlanStatus::Success,          PlanStatus::NoPath,
                                    PlanStatus::Timeout,          PlanStatus::OutOfNodes,
                                    PlanStatus::StartInCollision, PlanStatus::GoalInCollision,
                                    PlanStatus::OptimizerFailed,  PlanStatus::VerificationFailed,
                                    PlanStatus::Unreachable,      PlanStatus::DynamicUnsupported};

/** A double as JSON; non-finite values become null (JSON has no NaN). */
json number(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

template <typename Vec>
json row(const Vec& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(number(v[i]));
  return out;
}

json payloadJson(const Payload& p) {
  return {{"shape", p.shape == Payload::Shape::Box ? "box" : "cylinder"},
          {"size", row(p.size)},
          {"mass", number(p.mass)},
          {"offset", row(p.offset)}};
}

json endpointJson(const PlanEndpoint& e) {
  return {{"position", row(e.position)}, {"radius", number(e.radius)}};
}

json sceneJson(const PlanRecord& plan) {
  json scene = {{"path", plan.scenePath},
                {"name", plan.sceneName},
                {"bounds", {{"min", row(plan.boundsMin)}, {"max", row(plan.boundsMax)}}}};
  if (plan.start) scene["start"] = endpointJson(*plan.start);
  if (plan.goal) scene["goal"] = endpointJson(*plan.goal);
  return scene;
}

json samplesJson(const PiecewiseTrajectory& trajectory, double sampleRate, double yaw) {
  json s = {{"rate_hz", sampleRate}};
  for (const char* key : {"t", "p", "v", "a", "jerk", "r", "r_dot", "r_ddot", "q", "omega"})
    s[key] = json::array();
  if (trajectory.empty()) return s;
  for (const FlatSample& f : sampleTrajectory(trajectory, 1.0 / sampleRate, yaw)) {
    s["t"].push_back(number(f.t));
    s["p"].push_back(row(f.p));
    s["v"].push_back(row(f.v));
    s["a"].push_back(row(f.a));
    s["jerk"].push_back(row(f.jerk));
    s["r"].push_back(number(f.r));
    s["r_dot"].push_back(number(f.rDot));
    s["r_ddot"].push_back(number(f.rDdot));
    s["q"].push_back(row(f.q));
    s["omega"].push_back(row(f.omega));
  }
  return s;
}

/** Typed access to a parsed plan; every fault is an InputError naming the file and key. */
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(path_, key + ": " + what);
  }
  const json& member(const json& object, const std::string& name, const std::string& key) const {
    if (!object.is_object()) fail(key, "must be an object");
    const auto it = object.find(name);
    if (it == object.end()) fail(key.empty() ? name : key + "." + name, "missing key");
    return *it;
  }
  const json* optional(const json& object, const std::string& name) const {
    const auto it = object.find(name);
    return it == object.end() || it->is_null() ? nullptr : &*it;
  }
  double finite(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "must be finite");
    return x;
  }
  /** A number, or null for a value that was not finite when written. */
  double numberOrNull(const json& v, const std::string& key) const {
    return v.is_null() ? std::nan("") : finite(v, key);
  }
  std::string string(const json& v, const std::string& key) const {
    if (!v.is_string()) fail(key, "must be a string");
    return v.get<std::string>();
  }
  const json& array(const json& v, const std::string& key, std::size_t size = 0) const {
    if (!v.is_array()) fail(key, "must be an array");
    if (size && v.size() != size)
      fail(key, "must have " + std::to_string(size) + " entries, has " + std::to_string(v.size()));
    return v;
  }
  Eigen::Vector3d vector3(const json& v, const std::string& key) const {
    array(v, key, 3);
    return Eigen::Vector3d(finite(v[0], key + "[0]"), finite(v[1], key + "[1]"), finite(v[2], key + "[2]"));
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

PlanStatus readStatus(const Reader& in, const json& v, const std::string& key) {
  const std::string text = in.string(v, key);
  for (PlanStatus s : kStatuses)
    if (text == toString(s)) return s;
  in.fail(key, "unknown status '" + text + "'");
}

FrontEndResult readFrontend(const Reader& in, const json& f) {
  FrontEndResult out;
  if (!f.is_object()) in.fail("frontend", "must be an object");
  if (const json* name = in.optional(f, "name")) out.frontend = in.string(*name, "frontend.name");
  if (const json* status = in.optional(f, "status")) out.status = readStatus(in, *status, "frontend.status");
  if (const json* message = in.optional(f, "message")) out.message = in.string(*message, "frontend.message");
  const json& waypoints = in.array(in.member(f, "waypoints", "frontend"), "frontend.waypoints");
  const json* velocities = in.optional(f, "velocities");
  if (velocities && in.array(*velocities, "frontend.velocities").size() != waypoints.size())
    in.fail("frontend.velocities", "must have one entry per waypoint");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const std::string key = "frontend.waypoints[" + std::to_string(i) + "]";
    const json& w = in.array(waypoints[i], key, 5);
    Waypoint wp;
    wp.t = in.finite(w[0], key + "[0]");
    wp.p = Eigen::Vector3d(in.finite(w[1], key + "[1]"), in.finite(w[2], key + "[2]"),
                           in.finite(w[3], key + "[3]"));
    wp.r = in.finite(w[4], key + "[4]");
    if (velocities && !(*velocities)[i].is_null()) {
      const std::string vkey = "frontend.velocities[" + std::to_string(i) + "]";
      const json& v = in.array((*velocities)[i], vkey, 4);
      wp.v = Eigen::Vector3d(in.finite(v[0], vkey + "[0]"), in.finite(v[1], vkey + "[1]"),
                             in.finite(v[2], vkey + "[2]"));
      wp.vr = in.finite(v[3], vkey + "[3]");
      wp.hasVelocity = true;
    }
    out.waypoints.push_back(wp);
  }
  if (const json* expanded = in.optional(f, "expanded_nodes")) {
    if (!expanded->is_number_unsigned()) in.fail("frontend.expanded_nodes", "must be a non-negative integer");
    out.stats.expandedNodes = expanded->get<std::size_t>();
  }
  if (const json* wall = in.optional(f, "wall_time_s"))
    out.stats.wallTimeS = in.finite(*wall, "frontend.wall_time_s");
  if (const json* cost = in.optional(f, "cost")) out.stats.cost = in.finite(*cost, "frontend.cost");
  if (const json* length = in.optional(f, "path_length"))
    out.stats.pathLength = in.finite(*length, "frontend.path_length");
  return out;
}

PlanEndpoint readEndpoint(const Reader& in, const json& e, const std::string& key) {
  PlanEndpoint out;
  out.position = in.vector3(in.member(e, "position", key), key + ".position");
  out.radius = in.finite(in.member(e, "radius", key), key + ".radius");
  if (!(out.radius > 0.0)) in.fail(key + ".radius", "must be > 0");
  return out;
}

void readScene(const Reader& in, const json& scene, PlanRecord& plan) {
  if (!scene.is_object()) in.fail("scene", "must be an object");
  if (const json* p = in.optional(scene, "path")) plan.scenePath = in.string(*p, "scene.path");
  if (const json* n = in.optional(scene, "name")) plan.sceneName = in.string(*n, "scene.name");
  if (const json* bounds = in.optional(scene, "bounds")) {
    plan.boundsMin = in.vector3(in.member(*bounds, "min", "scene.bounds"), "scene.bounds.min");
    plan.boundsMax = in.vector3(in.member(*bounds, "max", "scene.bounds"), "scene.bounds.max");
  }
  if (const json* start = in.optional(scene, "start")) plan.start = readEndpoint(in, *start, "scene.start");
  if (const json* goal = in.optional(scene, "goal")) plan.goal = readEndpoint(in, *goal, "scene.goal");
}

// Every entry must be a number (or null); a stage this version does not know is skipped, so a
// plan written by a later version with more stages still reads.
StageTimings readTimings(const Reader& in, const json& t) {
  if (!t.is_object()) in.fail("timings", "must be an object");
  StageTimings out;
  const std::string suffix = "_time_s";
  for (const auto& [key, value] : t.items()) {
    const double seconds = in.numberOrNull(value, "timings." + key);
    if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.set(key.substr(0, key.size() - suffix.size()), seconds);
  }
  return out;
}

PiecewiseTrajectory readTrajectory(const Reader& in, const json& t, double& yaw) {
  if (!t.is_object()) in.fail("trajectory", "must be an object");
  yaw = 0.0;
  if (const json* y = in.optional(t, "yaw")) yaw = in.finite(*y, "trajectory.yaw");
  const json& pieces = in.array(in.member(t, "pieces", "trajectory"), "trajectory.pieces");
  std::vector<TrajectoryPiece> out;
  out.reserve(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::string key = "trajectory.pieces[" + std::to_string(i) + "]";
    TrajectoryPiece piece;
    piece.duration = in.finite(in.member(pieces[i], "duration", key), key + ".duration");
    if (!(piece.duration > 0.0)) in.fail(key + ".duration", "must be > 0");
    const json& c = in.array(in.member(pieces[i], "coefficients", key), key + ".coefficients", 6);
    for (int k = 0; k < 6; ++k) {
      const std::string rkey = key + ".coefficients[" + std::to_string(k) + "]";
      const json& r = in.array(c[static_cast<std::size_t>(k)], rkey, 4);
      for (int d = 0; d < 4; ++d)
        piece.coefficients(k, d) =
            in.finite(r[static_cast<std::size_t>(d)], rkey + "[" + std::to_string(d) + "]");
    }
    out.push_back(piece);
  }
  return PiecewiseTrajectory(std::move(out));
}

}  // namespace

PlanStatus parsePlanStatus(const std::string& text, const std::string& where) {
  std::string choices;
  for (PlanStatus s : kStatuses) {
    if (text == toString(s)) return s;
    choices += (choices.empty() ? "" : ", ") + std::string(toString(s));
  }
  throw InputError(where, "unknown status '" + text + "' (expected one of: " + choices + ")");
}

// Keys end in `_time_s` like every wall-clock field, so comparisons that strip those keep working.
json toJson(const StageTimings& timings) {
  json out = json::object();
  for (const auto& [name, seconds] : timings.entries()) out[name + "_time_s"] = number(seconds);
  return out;
}

json toJson(const FrontEndResult& result) {
  json waypoints = json::array(), velocities = json::array();
  bool anyVelocity = false;
  for (const Waypoint& w : result.waypoints) {
    waypoints.push_back({number(w.t), number(w.p.x()), number(w.p.y()), number(w.p.z()), number(w.r)});
    velocities.push_back(w.hasVelocity ? json{number(w.v.x()), number(w.v.y()), number(w.v.z()), number(w.vr)}
                                       : json(nullptr));
    anyVelocity = anyVelocity || w.hasVelocity;
  }
  json out = {{"name", result.frontend},
              {"status", toString(result.status)},
              {"message", result.message},
              {"waypoints", waypoints},
              {"expanded_nodes", result.stats.expandedNodes},
              {"wall_time_s", number(result.stats.wallTimeS)},
              {"cost", number(result.stats.cost)},
              {"path_length", number(result.stats.pathLength)}};
  if (anyVelocity) out["velocities"] = velocities;
  return out;
}

json toJson(const PlanRecord& plan, double sampleRate) {
  if (!std::isfinite(sampleRate) || sampleRate <= 0.0)
    throw InputError("sample rate", "must be a finite number > 0");
  json metrics = json::object();
  for (const auto& [key, value] : plan.metrics) metrics[key] = number(value);
  json pieces = json::array();
  for (const TrajectoryPiece& piece : plan.trajectory.pieces()) {
    json coefficients = json::array();
    for (int k = 0; k < 6; ++k) coefficients.push_back(row(piece.coefficients.row(k)));
    pieces.push_back({{"duration", piece.duration}, {"coefficients", coefficients}});
  }
  json out = {{"status", toString(plan.status)},
              {"message", plan.message},
              {"pipeline", plan.pipeline},
              {"seed", plan.seed},
              {"scene", sceneJson(plan)},
              {"radius_mode", plan.radiusMode},
              {"payload", plan.payload ? payloadJson(*plan.payload) : json(nullptr)},
              {"frontend", toJson(plan.frontend)},
              {"metrics", metrics},
              {"trajectory",
               {{"yaw", number(plan.yaw)},
                {"duration", plan.trajectory.duration()},
                {"pieces", pieces},
                {"samples", samplesJson(plan.trajectory, sampleRate, plan.yaw)}}},
              {"attempts", plan.attempts},
              {"wall_time_s", number(plan.wallTimeS)}};
  if (plan.frontendOnly) out["frontend_only"] = true;
  if (plan.timings) out["timings"] = toJson(*plan.timings);
  return out;
}

PlanRecord readPlanFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "cannot open file");
  std::stringstream buffer;
  buffer << file.rdbuf();
  // Copying, printing and destroying a json value recurse: cap the nesting while parsing so a
  // hostile file cannot overflow the stack (a plan nests about six levels deep).
  constexpr int kMaxDepth = 64;
  struct TooDeep {};
  json root;
  try {
    root = json::parse(buffer.str(), [](int depth, json::parse_event_t, json&) {
      if (depth > kMaxDepth) throw TooDeep{};
      return true;
    });
  } catch (const TooDeep&) {
    throw InputError(path, "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
  } catch (const json::exception& e) {
    throw InputError(path, std::string("not valid JSON (") + e.what() + ")");
  }
  const Reader in(path);
  if (!root.is_object()) in.fail("(top level)", "must be an object");
  try {
    PlanRecord plan;
    plan.status = readStatus(in, in.member(root, "status", ""), "status");
    if (const json* message = in.optional(root, "message")) plan.message = in.string(*message, "message");
    if (const json* pipeline = in.optional(root, "pipeline")) {
      if (!pipeline->is_object()) in.fail("pipeline", "must be an object");
      plan.pipeline = *pipeline;
    }
    if (const json* seed = in.optional(root, "seed")) {
      if (!seed->is_number_unsigned()) in.fail("seed", "must be a non-negative integer");
      plan.seed = seed->get<std::uint64_t>();
    }
    if (const json* scene = in.optional(root, "scene")) readScene(in, *scene, plan);

    if (const json* mode = in.optional(root, "radius_mode"))
      plan.radiusMode = in.string(*mode, "radius_mode");
    if (const json* p = in.optional(root, "payload")) {
      Payload payload;
      const std::string shape = in.string(in.member(*p, "shape", "payload"), "payload.shape");
      if (shape != "box" && shape != "cylinder") in.fail("payload.shape", "must be box or cylinder");
      payload.shape = parsePayloadShape(shape, path);
      payload.size = in.vector3(in.member(*p, "size", "payload"), "payload.size");
      payload.mass = in.finite(in.member(*p, "mass", "payload"), "payload.mass");
      payload.offset = in.vector3(in.member(*p, "offset", "payload"), "payload.offset");
      try {
        payload.validate("payload");
      } catch (const InputError& e) {
        throw InputError(path, e.what());
      }
      plan.payload = payload;
    }

    if (const json* frontend = in.optional(root, "frontend")) plan.frontend = readFrontend(in, *frontend);
    if (const json* metrics = in.optional(root, "metrics")) {
      if (!metrics->is_object()) in.fail("metrics", "must be an object");
      for (const auto& [key, value] : metrics->items())
        plan.metrics[key] = in.numberOrNull(value, "metrics." + key);
    }
    plan.trajectory = readTrajectory(in, in.member(root, "trajectory", ""), plan.yaw);
    if (const json* only = in.optional(root, "frontend_only")) {
      if (!only->is_boolean()) in.fail("frontend_only", "must be true or false");
      plan.frontendOnly = only->get<bool>();
    }
    if (const json* attempts = in.optional(root, "attempts")) {
      if (!attempts->is_number_unsigned() || attempts->get<std::uint64_t>() > 1000)
        in.fail("attempts", "must be an integer in [0, 1000]");
      plan.attempts = attempts->get<int>();
    }
    if (const json* wall = in.optional(root, "wall_time_s")) plan.wallTimeS = in.finite(*wall, "wall_time_s");
    if (const json* timings = in.optional(root, "timings")) plan.timings = readTimings(in, *timings);
    return plan;
  } catch (const json::exception& e) {
    // Defensive: a type mismatch the checks above did not foresee is still bad input, not a crash.
    throw InputError(path, std::string("malformed plan (") + e.what() + ")");
  }
}

}  // namespace morphplan
