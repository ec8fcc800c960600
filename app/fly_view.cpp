#include "app/fly_view.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.h"

namespace morphplan::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double rounded(double x, double scale = 1e4) {
  return std::round(x * scale) / scale;
}

/** The CSV's rows as fields, header dropped; InputError when missing or its header differs. */
std::vector<std::vector<std::string>> readCsv(const fs::path& path, const std::string& header) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "no such file (not a `morphplan fly` output folder?)");
  std::string line;
  if (!std::getline(in, line) || line != header) throw InputError(path.string(), "unexpected header");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(std::move(fields));
  }
  return rows;
}

double number(const std::vector<std::string>& row, std::size_t i, const fs::path& path) {
  try {
    if (i < row.size()) return std::stod(row[i]);
  } catch (const std::exception&) {
  }
  throw InputError(path.string(), "malformed number in column " + std::to_string(i + 1));
}

const char* kLogHeader = "t,x,y,z,vx,vy,vz,qw,qx,qy,qz,r,x_ref,y_ref,z_ref,vx_ref,vy_ref,vz_ref,r_ref,events";

json flightLog(const fs::path& path, json& events) {
  const auto rows = readCsv(path, kLogHeader);
  const std::size_t stride = std::max<std::size_t>(1, (rows.size() + 3999) / 4000);
  json t = json::array(), ref = json::array(), act = json::array(), err = json::array(), rRef = json::array(),
       rAct = json::array();
  double sq = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    double e2 = 0.0;
    for (int k = 0; k < 3; ++k) e2 += std::pow(number(row, 1 + k, path) - number(row, 12 + k, path), 2);
    sq += e2;
    if (row.size() > 19 && !row[19].empty()) {
      std::stringstream ss(row[19]);
      std::string name;
      while (std::getline(ss, name, ';')) events.push_back({{"t", number(row, 0, path)}, {"name", name}});
    }
    if (i % stride != 0) continue;
    t.push_back(rounded(number(row, 0, path)));
    for (int k = 0; k < 3; ++k) {
      ref.push_back(rounded(number(row, 12 + k, path)));
      act.push_back(rounded(number(row, 1 + k, path)));
    }
    err.push_back(rounded(std::sqrt(e2), 1e5));
    rRef.push_back(rounded(number(row, 18, path), 1e5));
    rAct.push_back(rounded(number(row, 11, path), 1e5));
  }
  const double rmse = rows.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(rows.size()));
  json series = {{"name", "flight"}, {"rows", rows.size()}, {"rmse_m", rmse}, {"t", t},
                 {"ref", ref},       {"act", act},          {"err", err},     {"r_ref", rRef}};
  series["r_act"] = rAct;
  return {{"file", path.filename().string()}, {"controllers", json::array({series})}};
}

/** committed.csv grouped by commit: kind, commit time and the samples as waypoints. */
void committedPlans(const fs::path& path, const std::string& pipeline, std::size_t maxPlans, FlyView& view) {
  struct Commit {
    double t0 = 0.0;
    std::string kind;
    std::vector<Waypoint> waypoints;
  };
  std::map<int, Commit> commits;
  for (const auto& row : readCsv(path, "index,commit_t,kind,discontinuity,t_local,t,x,y,z,r")) {
    Commit& c = commits[static_cast<int>(number(row, 0, path))];
    c.t0 = number(row, 1, path);
    c.kind = row.size() > 2 ? row[2] : "";
    Waypoint w;
    w.t = number(row, 5, path);
    w.p = Eigen::Vector3d(number(row, 6, path), number(row, 7, path), number(row, 8, path));
    w.r = number(row, 9, path);
    c.waypoints.push_back(w);
  }
  std::size_t planCount = 0;
  for (const auto& [i, c] : commits) planCount += c.kind == "plan";
  const std::size_t keepEvery =
      std::max<std::size_t>(1, (planCount + maxPlans - 1) / std::max<std::size_t>(1, maxPlans));
  std::size_t seen = 0;
  for (const auto& [i, c] : commits) {
    if (c.kind == "plan" && seen++ % keepEvery != 0) continue;
    PlanRecord plan;
    plan.status = PlanStatus::Success;
    plan.pipeline = {{"name", pipeline + " " + c.kind}};
    plan.frontend.frontend = c.kind;
    plan.frontend.waypoints = c.waypoints;
    std::ostringstream label;
    label << "commit " << i << " @ " << rounded(c.t0, 100) << " s (" << c.kind << ")";
    view.plans.push_back(std::move(plan));
    view.labels.push_back(label.str());
  }
}

}  // namespace

FlyView readFlyView(const std::string& dir, std::size_t maxPlans, std::size_t maxReveals) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw InputError(dir, "not a directory");
  FlyView view;
  std::ifstream summaryFile(root / "fly.json");
  if (!summaryFile) throw InputError((root / "fly.json").string(), "no such file");
  json summary;
  try {
    summary = json::parse(summaryFile);
  } catch (const std::exception&) {
    throw InputError((root / "fly.json").string(), "not valid JSON");
  }
  json events = json::array(), reveals = json::array();
  view.log = flightLog(root / "log.csv", events);
  committedPlans(root / "committed.csv", summary.value("pipeline", std::string("fly")), maxPlans, view);
  const auto revealRows = readCsv(root / "map_reveals.csv", "t,x,y,z");
  for (std::size_t i = 0; i < revealRows.size() && i < maxReveals; ++i) {
    const auto& r = revealRows[i];
    reveals.push_back({{"t", number(r, 0, root / "map_reveals.csv")},
                       {"p", {number(r, 1, root), number(r, 2, root), number(r, 3, root)}}});
  }
  view.timeline = {
      {"summary", summary}, {"events", events}, {"reveals", reveals}, {"reveals_total", revealRows.size()}};
  return view;
}

}  // namespace morphplan::app
