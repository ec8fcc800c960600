#include "app/view_page.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/view_obstacles.h"
#include "core/errors.h"
#include "core/octree_boxes.h"
#include "core/robot_model.h"
#include "core/trajectory.h"
#include "pipeline/track_csv.h"

namespace morphplan::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/** Rounds to `digits` decimals so the page carries no meaningless noise (and stays small). */
double rounded(double x, double scale = 1e4) {
  return std::round(x * scale) / scale;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json vec(const Eigen::Vector3d& v, double scale = 1e4) {
  return json::array({rounded(v.x(), scale), rounded(v.y(), scale), rounded(v.z(), scale)});
}

// The map as boxes of grid cells, flattened (x0, y0, z0, nx, ny, nz per box).
json mapJson(const Scene& scene, std::size_t maxBoxes) {
  const OctreeBoxes map = octreeBoxes(*scene.octree, maxBoxes);
  json flat = json::array();
  for (const CellBox& b : map.boxes) {
    for (int v : {b.x0, b.y0, b.z0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1, b.z1 - b.z0 + 1}) flat.push_back(v);
  }
  return {{"resolution", map.resolution},
          {"cell", map.cell},
          {"occupied_leaves", map.occupiedLeaves},
          {"box_count", map.boxes.size()},
          {"boxes", std::move(flat)}};
}

json sceneJson(const Scene& scene, std::size_t maxBoxes) {
  json out = {{"name", scene.name},
              {"path", scene.sourcePath},
              {"bounds", {{"min", vec(scene.bounds.min)}, {"max", vec(scene.bounds.max)}}},
              {"map", mapJson(scene, maxBoxes)}};
  if (scene.start) out["start"] = vec(scene.start->position);
  if (scene.goal) out["goal"] = vec(scene.goal->position);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Plans.

/** Samples for the page: the optimised trajectory at 100 Hz, or (front-end-only plans) the
 *  waypoints interpolated linearly so the robot can still be played along the path. */
json samplesJson(const PlanRecord& plan) {
  json t = json::array(), p = json::array(), q = json::array(), r = json::array(), speed = json::array(),
       acc = json::array(), rdot = json::array();
  if (!plan.trajectory.empty()) {
    for (const FlatSample& s : sampleTrajectory(plan.trajectory, 0.01, plan.yaw)) {
      t.push_back(rounded(s.t));
      for (int k = 0; k < 3; ++k) p.push_back(rounded(s.p[k]));
      for (int k = 0; k < 4; ++k) q.push_back(rounded(s.q[k]));
      r.push_back(rounded(s.r, 1e5));
      rdot.push_back(rounded(s.rDot));
      speed.push_back(rounded(s.v.norm()));
      acc.push_back(rounded(s.a.norm()));
    }
    return {{"source", "trajectory"}, {"t", t},         {"p", p},    {"q", q}, {"r", r},
            {"r_dot", rdot},          {"speed", speed}, {"acc", acc}};
  }
  const auto& w = plan.frontend.waypoints;
  if (w.size() < 2) return nullptr;
  const double dt = 0.01, duration = w.back().t - w.front().t;
  const std::size_t n = static_cast<std::size_t>(std::floor(duration / dt)) + 1;
  std::size_t seg = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = std::min(w.front().t + static_cast<double>(i) * dt, w.back().t);
    while (seg + 2 < w.size() && w[seg + 1].t < ti) ++seg;
    const double span = w[seg + 1].t - w[seg].t;
    const double s = span > 0 ? std::clamp((ti - w[seg].t) / span, 0.0, 1.0) : 1.0;
    const Eigen::Vector3d pi = w[seg].p + s * (w[seg + 1].p - w[seg].p);
    t.push_back(rounded(ti));
    for (int k = 0; k < 3; ++k) p.push_back(rounded(pi[k]));
    for (double v : {1.0, 0.0, 0.0, 0.0}) q.push_back(v);
    r.push_back(rounded(w[seg].r + s * (w[seg + 1].r - w[seg].r), 1e5));
    rdot.push_back(span > 0 ? rounded((w[seg + 1].r - w[seg].r) / span) : 0.0);
    speed.push_back(span > 0 ? rounded((w[seg + 1].p - w[seg].p).norm() / span) : 0.0);
    acc.push_back(nullptr);
  }
  return {{"source", "frontend"}, {"t", t},         {"p", p},    {"q", q}, {"r", r},
          {"r_dot", rdot},        {"speed", speed}, {"acc", acc}};
}

std::string planLabel(const PlanRecord& plan, const std::string& path) {
  std::string label;
  if (plan.pipeline.is_object() && plan.pipeline.contains("name") && plan.pipeline["name"].is_string())
    label = plan.pipeline["name"].get<std::string>();
  if (!plan.radiusMode.empty() && label.find(plan.radiusMode) == std::string::npos)
    label += (label.empty() ? "" : " \xc2\xb7 ") + plan.radiusMode;
  return label.empty() ? fs::path(path).stem().string() : label;
}

json planJson(const PlanRecord& plan, const std::string& path) {
  json waypoints = json::array();
  for (const Waypoint& w : plan.frontend.waypoints)
    waypoints.push_back(
        {rounded(w.t), rounded(w.p.x()), rounded(w.p.y()), rounded(w.p.z()), rounded(w.r, 1e5)});
  json metrics = json::object();
  for (const auto& [key, value] : plan.metrics)
    metrics[key] = std::isfinite(value) ? json(value) : json(nullptr);
  json out = {
      {"label", planLabel(plan, path)},
      {"file", fs::path(path).filename().string()},
      {"status", toString(plan.status)},
      {"message", plan.message},
      {"radius_mode", plan.radiusMode},
      {"pipeline", plan.pipeline},
      {"seed", plan.seed},
      {"metrics", metrics},
      {"frontend",
       {{"name", plan.frontend.frontend},
        {"waypoints", waypoints},
        {"expanded_nodes", plan.frontend.stats.expandedNodes},
        {"wall_time_s", plan.frontend.stats.wallTimeS},
        {"cost", plan.frontend.stats.cost}}},
      {"duration", plan.trajectory.empty() ? (waypoints.empty() ? 0.0 : plan.frontend.waypoints.back().t)
                                           : plan.trajectory.duration()},
      {"samples", samplesJson(plan)}};
  if (plan.payload) {
    out["payload"] = {{"shape", plan.payload->shape == Payload::Shape::Box ? "box" : "cylinder"},
                      {"size", vec(plan.payload->size)},
                      {"offset", vec(plan.payload->offset)},
                      {"mass", plan.payload->mass}};
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Tracking logs (read by pipeline/track_csv.h).

json logJson(const std::string& path) {
  const TrackLog log = readTrackCsv(path);
  json controllers = json::array();
  for (const TrackSeries& s : log.series) {
    // Keep at most ~4000 points per controller: the charts cannot show more at page width.
    const std::size_t stride = std::max<std::size_t>(1, (s.t.size() + 3999) / 4000);
    json t = json::array(), ref = json::array(), act = json::array(), err = json::array(),
         rRef = json::array(), rAct = json::array();
    double sq = 0.0;
    for (double e : s.err) sq += e * e;
    for (std::size_t i = 0; i < s.t.size(); i += stride) {
      t.push_back(rounded(s.t[i]));
      for (int k = 0; k < 3; ++k) {
        ref.push_back(rounded(s.ref[3 * i + k]));
        act.push_back(rounded(s.act[3 * i + k]));
      }
      err.push_back(rounded(s.err[i], 1e5));
      if (!s.rRef.empty()) rRef.push_back(rounded(s.rRef[i], 1e5));
      if (!s.rAct.empty()) rAct.push_back(rounded(s.rAct[i], 1e5));
    }
    controllers.push_back({{"name", s.controller},
                           {"rows", s.t.size()},
                           {"rmse_m", std::sqrt(sq / static_cast<double>(s.err.size()))},
                           {"t", t},
                           {"ref", ref},
                           {"act", act},
                           {"err", err},
                           {"r_ref", rRef},
                           {"r_act", rAct}});
  }
  return {{"file", fs::path(path).filename().string()}, {"controllers", controllers}};
}

// ---------------------------------------------------------------------------------------------

json robotJson() {
  try {
    const RobotModelPtr robot = RobotModel::loadDefault();
    json rotors = json::array();
    for (int i = 0; i <= 8; ++i) {
      const double r = robot->minRadius() + (robot->maxRadius() - robot->minRadius()) * i / 8.0;
      json at = json::array();
      for (const auto& l : robot->rotorPositions(r)) at.push_back(vec(l, 1e5));
      rotors.push_back({{"r", r}, {"positions", at}});
    }
    return {{"r_min", robot->minRadius()},
            {"r_max", robot->maxRadius()},
            {"height", robot->height()},
            {"rotors", rotors}};
  } catch (const std::exception& e) {
    // The page still shows the ring at its radius; only the rotor placement is schematic.
    std::cerr << "warning: robot model not loaded (" << e.what() << "): rotors drawn schematically\n";
    return {{"r_min", 0.131}, {"r_max", 0.211}, {"height", 0.10}, {"rotors", nullptr}};
  }
}

/** JSON inside <script>: "</" must not appear (it could close the element). */
std::string scriptSafe(std::string text) {
  for (std::size_t pos = 0; (pos = text.find("</", pos)) != std::string::npos; pos += 3)
    text.replace(pos, 2, "<\\/");
  for (std::size_t pos = 0; (pos = text.find("<!--", pos)) != std::string::npos; pos += 5)
    text.replace(pos, 4, "<\\!--");
  return text;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

fs::path findViewerBundle() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("MORPHPLAN_VIEWER_DIST")) {
    candidates.emplace_back(env);  // explicit choice: no fallback
  } else {
#ifdef MORPHPLAN_SOURCE_DIR
    candidates.emplace_back(fs::path(MORPHPLAN_SOURCE_DIR) / "viewer" / "dist");
#endif
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "morphplan" / "viewer");
  }
  for (const auto& dir : candidates)
    if (fs::is_regular_file(dir / "viewer.js")) return dir;
  throw InputError("viewer/dist/viewer.js", "not built; run: (cd viewer && npm ci && npm run build)");
}

json viewPageData(const Scene& scene, const std::vector<PlanRecord>& plans,
                  const std::vector<std::string>& planPaths, const std::vector<std::string>& logPaths,
                  const std::string& title, std::size_t maxBoxes) {
  json data = {{"version", 1}, {"title", title.empty() ? "morphplan: " + scene.name : title}};
  data["scene"] = sceneJson(scene, maxBoxes);
  data["robot"] = robotJson();
  data["plans"] = json::array();
  std::map<std::string, int> labelCount;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    data["plans"].push_back(planJson(plans[i], planPaths[i]));
    ++labelCount[data["plans"].back()["label"].get<std::string>()];
  }
  // Equal names (same pipeline twice) get the file name, so the legend tells them apart.
  for (auto& plan : data["plans"])
    if (labelCount[plan["label"].get<std::string>()] > 1)
      plan["label"] = plan["label"].get<std::string>() + " (" + plan["file"].get<std::string>() + ")";
  data["logs"] = json::array();
  for (const auto& path : logPaths) data["logs"].push_back(logJson(path));
  data["duration_s"] = pageDurationS(data, scene);
  data["scene"]["moving_obstacles"] = movingObstaclesJson(scene, data["duration_s"].get<double>());
  return data;
}

std::string viewPageHtml(const json& data) {
  const fs::path bundle = findViewerBundle();
  std::string js = readText((bundle / "viewer.js").string());
  if (js.find("</script") != std::string::npos)
    throw InputError((bundle / "viewer.js").string(),
                     "contains '</script' and cannot be inlined; rebuild it");
  const std::string css = fs::exists(bundle / "viewer.css") ? readText((bundle / "viewer.css").string()) : "";

  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + htmlEscape(data["title"].get<std::string>()) + "</title>\n";
  html += "<style>\n" + scriptSafe(css) + "\n</style>\n</head>\n<body>\n<div id=\"app\"></div>\n";
  html +=
      "<script type=\"application/json\" id=\"morphplan-data\">" + scriptSafe(data.dump()) + "</script>\n";
  html += "<script>\n" + js + "\n</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace morphplan::app
