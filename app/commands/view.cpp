// `morphplan view`: one self-contained HTML page (no server, opens from file://) showing plans,
// their scene and tracking logs. The page is the bundled viewer (viewer/dist) with the data
// inlined as JSON; the heavy lifting here is turning an octree into few enough boxes to draw.
#include <octomap/OcTree.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "app/command.h"
#include "core/errors.h"
#include "core/plan_record.h"
#include "core/robot_model.h"
#include "core/scene.h"
#include "core/trajectory.h"

namespace morphplan::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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

// ---------------------------------------------------------------------------------------------
// Map export: occupied leaves -> unit cells of a grid -> greedy merge into boxes (x runs, then
// equal runs across y, then equal rectangles across z). Thin walls collapse to a few boxes
// each, so a 144k-leaf building scan draws as one instanced mesh of tens of thousands of boxes.

struct CellBox {
  int x0, y0, z0, x1, y1, z1;  // inclusive cell indices
};

constexpr int kOffset = 1 << 20;
constexpr std::uint64_t kMask = (1u << 21) - 1;

std::uint64_t packCell(long x, long y, long z) {
  return (static_cast<std::uint64_t>(z + kOffset) << 42) | (static_cast<std::uint64_t>(y + kOffset) << 21) |
         static_cast<std::uint64_t>(x + kOffset);
}

/** Occupied cells of size `cell` (a power-of-two multiple of the resolution); false when more
 *  than `maxCells` would be needed (large pruned leaves expand into many cells). */
bool occupiedCells(const octomap::OcTree& tree, double cell, std::size_t maxCells,
                   std::vector<std::uint64_t>& cells) {
  cells.clear();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = it.getSize() / 2.0;
    const octomap::point3d c = it.getCoordinate();
    long lo[3], n[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = static_cast<long>(std::floor((c(k) - half) / cell + 1e-6));
      const long hi = static_cast<long>(std::ceil((c(k) + half) / cell - 1e-6));
      n[k] = std::max(1L, hi - lo[k]);
    }
    if (cells.size() + static_cast<std::size_t>(n[0] * n[1] * n[2]) > maxCells) return false;
    for (long z = 0; z < n[2]; ++z)
      for (long y = 0; y < n[1]; ++y)
        for (long x = 0; x < n[0]; ++x) cells.push_back(packCell(lo[0] + x, lo[1] + y, lo[2] + z));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return true;
}

std::vector<CellBox> mergeCells(const std::vector<std::uint64_t>& cells) {
  auto unpack = [](std::uint64_t key, int& x, int& y, int& z) {
    x = static_cast<int>(key & kMask) - kOffset;
    y = static_cast<int>((key >> 21) & kMask) - kOffset;
    z = static_cast<int>(key >> 42) - kOffset;
  };
  // x runs, in (z, y) order because the keys sort that way.
  std::vector<CellBox> runs;
  for (std::uint64_t key : cells) {
    int x, y, z;
    unpack(key, x, y, z);
    if (!runs.empty() && runs.back().z0 == z && runs.back().y0 == y && runs.back().x1 == x - 1)
      runs.back().x1 = x;
    else
      runs.push_back({x, y, z, x, y, z});
  }
  // Equal runs on consecutive y rows (same z) join.
  std::vector<CellBox> slabs;
  std::unordered_map<std::uint64_t, std::size_t> open;  // (x0, x1) -> slab index, for the current z
  int currentZ = 0;
  bool first = true;
  for (const CellBox& run : runs) {
    if (first || run.z0 != currentZ) {
      open.clear();
      currentZ = run.z0;
      first = false;
    }
    const std::uint64_t key =
        (static_cast<std::uint64_t>(run.x0 + kOffset) << 32) | static_cast<std::uint64_t>(run.x1 + kOffset);
    auto found = open.find(key);
    if (found != open.end() && slabs[found->second].y1 == run.y0 - 1) {
      slabs[found->second].y1 = run.y0;
    } else {
      open[key] = slabs.size();
      slabs.push_back(run);
    }
  }
  // Equal rectangles on consecutive z layers join.
  std::sort(slabs.begin(), slabs.end(), [](const CellBox& a, const CellBox& b) {
    return std::tie(a.x0, a.x1, a.y0, a.y1, a.z0) < std::tie(b.x0, b.x1, b.y0, b.y1, b.z0);
  });
  std::vector<CellBox> boxes;
  for (const CellBox& s : slabs) {
    if (!boxes.empty()) {
      CellBox& b = boxes.back();
      if (b.x0 == s.x0 && b.x1 == s.x1 && b.y0 == s.y0 && b.y1 == s.y1 && b.z1 == s.z0 - 1) {
        b.z1 = s.z1;
        continue;
      }
    }
    boxes.push_back(s);
  }
  return boxes;
}

json exportMap(const Scene& scene, std::size_t maxBoxes) {
  const octomap::OcTree& tree = *scene.octree;
  const double resolution = tree.getResolution();
  std::size_t leaves = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it)) ++leaves;
  std::vector<std::uint64_t> cells;
  std::vector<CellBox> boxes;
  double cell = resolution;
  for (int level = 0; level <= 8; ++level, cell *= 2.0) {
    if (!occupiedCells(tree, cell, 8'000'000, cells)) continue;
    boxes = mergeCells(cells);
    if (boxes.size() <= maxBoxes) break;
  }
  json flat = json::array();
  for (const CellBox& b : boxes) {
    for (int v : {b.x0, b.y0, b.z0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1, b.z1 - b.z0 + 1}) flat.push_back(v);
  }
  return {{"resolution", resolution},
          {"cell", cell},
          {"occupied_leaves", leaves},
          {"box_count", boxes.size()},
          {"boxes", std::move(flat)}};
}

json vec(const Eigen::Vector3d& v, double scale = 1e4) {
  return json::array({rounded(v.x(), scale), rounded(v.y(), scale), rounded(v.z(), scale)});
}

json sceneJson(const Scene& scene, std::size_t maxBoxes) {
  json out = {{"name", scene.name},
              {"path", scene.sourcePath},
              {"bounds", {{"min", vec(scene.bounds.min)}, {"max", vec(scene.bounds.max)}}},
              {"map", exportMap(scene, maxBoxes)}};
  if (scene.start) out["start"] = vec(scene.start->position);
  if (scene.goal) out["goal"] = vec(scene.goal->position);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Plans.

/** True when a and b agree to within a millimetre (bounds printed with a few decimals). */
bool sameBounds(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).cwiseAbs().maxCoeff() < 1e-3;
}

/** The plan must come from the scene shown: name and bounds recorded in it must match. */
void checkSameScene(const PlanRecord& plan, const std::string& planPath, const Scene& scene,
                    const std::string& scenePath) {
  if (!plan.sceneName.empty() && !scene.name.empty() && plan.sceneName != scene.name)
    throw InputError(planPath, "planned in scene '" + plan.sceneName + "', not in the map shown ('" +
                                   scene.name + "', " + scenePath + ")");
  const bool recorded =
      plan.boundsMin != Eigen::Vector3d::Zero() || plan.boundsMax != Eigen::Vector3d::Zero();
  if (recorded &&
      (!sameBounds(plan.boundsMin, scene.bounds.min) || !sameBounds(plan.boundsMax, scene.bounds.max)))
    throw InputError(planPath, "planned in other scene bounds than the map shown (" + scenePath + ")");
}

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
// Tracking logs: columns found by name, since the CSV layout belongs to the controller side.

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r')
      cell += c;
  }
  cells.push_back(cell);
  for (auto& s : cells) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return cells;
}

/** Classifies a column name: 'which' is 'r' (reference/desired), 'a' (actual) and `quantity`
 *  the rest ("x", "y", "z" for positions, "r" for the radius), after dropping qualifiers. */
void classifyColumn(const std::string& name, char& which, std::string& quantity) {
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::vector<std::string> tokens;
  std::string token;
  for (char c : lower + "_") {
    if (std::isalnum(static_cast<unsigned char>(c)))
      token += c;
    else if (!token.empty()) {
      tokens.push_back(token);
      token.clear();
    }
  }
  static const std::set<std::string> refWords{"ref",    "reference", "des",     "desired",
                                              "target", "sp",        "setpoint"};
  static const std::set<std::string> actWords{"act", "actual", "meas", "measured", "est", "state"};
  static const std::set<std::string> dropWords{"p", "pos", "position", "w", "world", "m"};
  which = 'a';
  quantity.clear();
  std::vector<std::string> rest;
  for (const auto& t : tokens) {
    if (refWords.count(t))
      which = 'r';
    else if (actWords.count(t))
      continue;
    else if (t == "px" || t == "py" || t == "pz")
      rest.push_back(t.substr(1));
    else if (t == "radius")
      rest.push_back("r");
    else if (!dropWords.count(t))
      rest.push_back(t);
  }
  if (rest.size() == 1) quantity = rest.front();
}

json logJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read tracking log");
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  const std::vector<std::string> header = splitCsvLine(line);
  int tCol = -1, controllerCol = -1, refCol[3] = {-1, -1, -1}, actCol[3] = {-1, -1, -1}, refR = -1, actR = -1;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    std::string lower;
    for (char c : header[i]) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "t" || lower == "time" || lower == "t_s" || lower == "time_s") {
      if (tCol < 0) tCol = i;
      continue;
    }
    if (lower == "controller" || lower == "controller_name") {
      controllerCol = i;
      continue;
    }
    char which;
    std::string quantity;
    classifyColumn(header[i], which, quantity);
    int* pos = which == 'r' ? refCol : actCol;
    for (int k = 0; k < 3; ++k)
      if (quantity == std::string(1, "xyz"[k]) && pos[k] < 0) pos[k] = i;
    if (quantity == "r" && which == 'r' && refR < 0) refR = i;
    if (quantity == "r" && which == 'a' && actR < 0) actR = i;
  }
  if (tCol < 0) throw InputError(path, "tracking log has no time column 't'");
  std::string columns;
  for (const auto& h : header) columns += (columns.empty() ? "" : ", ") + h;
  for (int k = 0; k < 3; ++k)
    if (refCol[k] < 0 || actCol[k] < 0)
      throw InputError(path, std::string("tracking log lacks a reference or actual '") + "xyz"[k] +
                                 "' position column (columns: " + columns + ")");

  struct Series {
    std::vector<double> t, ref, act, err, rRef, rAct;
  };
  std::vector<std::string> order;
  std::map<std::string, Series> byController;
  const std::string fallbackName = fs::path(path).stem().string();
  std::size_t lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line == "\r") continue;
    const auto cells = splitCsvLine(line);
    auto number = [&](int col) {
      if (col < 0 || col >= static_cast<int>(cells.size()))
        throw InputError(path, "line " + std::to_string(lineNo) + ": missing column");
      try {
        std::size_t used = 0;
        const double v = std::stod(cells[col], &used);
        if (used != cells[col].size()) throw std::invalid_argument("trailing");
        return v;
      } catch (const std::exception&) {
        if (cells[col] == "nan" || cells[col] == "NaN") return std::nan("");
        throw InputError(path, "line " + std::to_string(lineNo) + ": '" + cells[col] + "' in column '" +
                                   header[col] + "' is not a number");
      }
    };
    const std::string name =
        controllerCol >= 0 && controllerCol < static_cast<int>(cells.size()) && !cells[controllerCol].empty()
            ? cells[controllerCol]
            : fallbackName;
    if (!byController.count(name)) order.push_back(name);
    Series& s = byController[name];
    s.t.push_back(number(tCol));
    Eigen::Vector3d ref, act;
    for (int k = 0; k < 3; ++k) {
      ref[k] = number(refCol[k]);
      act[k] = number(actCol[k]);
      s.ref.push_back(ref[k]);
      s.act.push_back(act[k]);
    }
    s.err.push_back((act - ref).norm());
    if (refR >= 0) s.rRef.push_back(number(refR));
    if (actR >= 0) s.rAct.push_back(number(actR));
  }
  if (order.empty()) throw InputError(path, "tracking log has no rows");

  json controllers = json::array();
  for (const auto& name : order) {
    const Series& s = byController[name];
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
    controllers.push_back({{"name", name},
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

/** Directory holding viewer.js (+ viewer.css): $MORPHPLAN_VIEWER_DIST, the source tree's
 *  viewer/dist, or the installed share/morphplan/viewer. */
fs::path findBundle() {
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

struct ViewOptions {
  std::vector<std::string> plans;
  std::string scene, out, title;
  std::vector<std::string> logs;
  std::size_t maxBoxes = 60000;
};

/** Resolves the scene path recorded in a plan: as written, else relative to the plan file. */
std::string resolveRecordedScene(const std::string& recorded, const std::string& planPath) {
  if (recorded.empty()) throw InputError(planPath, "records no scene path; pass --scene FILE");
  if (fs::exists(recorded)) return recorded;
  const fs::path beside = fs::path(planPath).parent_path() / recorded;
  if (fs::exists(beside)) return beside.string();
  throw InputError(planPath, "its scene '" + recorded + "' does not exist; pass --scene FILE");
}

int runView(const ViewOptions& opt) {
  if (opt.plans.empty() && opt.scene.empty())
    throw InputError("view", "give plan JSON files and/or --scene FILE");
  std::vector<PlanRecord> plans;
  for (const auto& path : opt.plans) {
    if (!fs::is_regular_file(path)) throw InputError(path, "no such file");
    plans.push_back(readPlanFile(path));
  }
  const std::string scenePath =
      opt.scene.empty() ? resolveRecordedScene(plans.front().scenePath, opt.plans.front()) : opt.scene;
  if (!fs::is_regular_file(scenePath)) throw InputError(scenePath, "no such file");
  const ScenePtr scene = loadScene(scenePath);
  for (std::size_t i = 0; i < plans.size(); ++i) checkSameScene(plans[i], opt.plans[i], *scene, scenePath);

  json data = {{"version", 1}, {"title", opt.title.empty() ? "morphplan: " + scene->name : opt.title}};
  data["scene"] = sceneJson(*scene, opt.maxBoxes);
  data["robot"] = robotJson();
  data["plans"] = json::array();
  std::map<std::string, int> labelCount;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    data["plans"].push_back(planJson(plans[i], opt.plans[i]));
    ++labelCount[data["plans"].back()["label"].get<std::string>()];
  }
  // Equal names (same pipeline twice) get the file name, so the legend tells them apart.
  for (auto& plan : data["plans"])
    if (labelCount[plan["label"].get<std::string>()] > 1)
      plan["label"] = plan["label"].get<std::string>() + " (" + plan["file"].get<std::string>() + ")";
  data["logs"] = json::array();
  for (const auto& path : opt.logs) data["logs"].push_back(logJson(path));

  const fs::path bundle = findBundle();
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
  writeFileAtomically(opt.out, html);
  std::cerr << "view: " << plans.size() << " plan(s), " << opt.logs.size() << " log(s), "
            << data["scene"]["map"]["box_count"] << " boxes from " << data["scene"]["map"]["occupied_leaves"]
            << " occupied leaves -> " << opt.out << " (" << html.size() / 1024 << " KiB)\n";
  return 0;
}

CommandRegistrar reg({"", "view",
                      "Write a self-contained HTML page showing plans, their scene and tracking logs",
                      [](CLI::App& cmd) {
                        auto opt = std::make_shared<ViewOptions>();
                        cmd.add_option("plans", opt->plans, "Plan JSON files (from `morphplan plan`)");
                        cmd.add_option("--scene", opt->scene,
                                       "Scene YAML or .bt/.ot map (default: the plans' scene)");
                        cmd.add_option("--log", opt->logs, "Tracking CSV from `morphplan track` (repeatable)")
                            ->allow_extra_args(false);
                        cmd.add_option("--out", opt->out, "Output HTML file")->required();
                        cmd.add_option("--title", opt->title, "Page title");
                        cmd.add_option("--max-boxes", opt->maxBoxes,
                                       "Most map boxes to draw; the map is coarsened until it fits")
                            ->check(CLI::Range(100, 2000000));
                        return std::function<int()>([opt] { return runView(*opt); });
                      }});

}  // namespace
}  // namespace morphplan::app
