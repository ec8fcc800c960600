#include "app/fly_view.h"

#include <algorithm>
#include <array>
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
       rAct = json::array(), q = json::array();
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
    // Every event row is kept too, so the robot is drawn where each event happened.
    const bool eventRow = row.size() > 19 && !row[19].empty();
    if (i % stride != 0 && !eventRow && i + 1 != rows.size()) continue;
    t.push_back(rounded(number(row, 0, path)));
    for (int k = 0; k < 3; ++k) {
      ref.push_back(rounded(number(row, 12 + k, path)));
      act.push_back(rounded(number(row, 1 + k, path)));
    }
    for (int k = 0; k < 4; ++k) q.push_back(rounded(number(row, 7 + k, path)));
    err.push_back(rounded(std::sqrt(e2), 1e5));
    rRef.push_back(rounded(number(row, 18, path), 1e5));
    rAct.push_back(rounded(number(row, 11, path), 1e5));
  }
  const double rmse = rows.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(rows.size()));
  json series = {{"name", "flight"}, {"rows", rows.size()}, {"rmse_m", rmse}, {"t", t},
                 {"ref", ref},       {"act", act},          {"err", err},     {"r_ref", rRef}};
  series["r_act"] = rAct;
  series["q"] = q;
  return {{"file", path.filename().string()}, {"fly", true}, {"controllers", json::array({series})}};
}

/** committed.csv as one entry per commit: label, kind, commit time and its samples (global
 *  time, position, radius), every commit kept and each thinned alike when they are too many. */
json committedTrajectories(const fs::path& path, std::size_t maxSamples) {
  struct Commit {
    double t0 = 0.0, discontinuity = 0.0;
    std::string kind;
    std::vector<std::array<double, 5>> samples;  // t, x, y, z, r
  };
  std::map<int, Commit> commits;
  std::size_t total = 0;
  for (const auto& row : readCsv(path, "index,commit_t,kind,discontinuity,t_local,t,x,y,z,r")) {
    Commit& c = commits[static_cast<int>(number(row, 0, path))];
    c.t0 = number(row, 1, path);
    c.kind = row.size() > 2 ? row[2] : "";
    c.discontinuity = number(row, 3, path);
    c.samples.push_back({number(row, 5, path), number(row, 6, path), number(row, 7, path),
                         number(row, 8, path), number(row, 9, path)});
    ++total;
  }
  const std::size_t stride =
      std::max<std::size_t>(1, (total + maxSamples - 1) / std::max<std::size_t>(1, maxSamples));
  json out = json::array();
  for (const auto& [i, c] : commits) {
    json t = json::array(), p = json::array(), r = json::array();
    for (std::size_t k = 0; k < c.samples.size(); ++k) {
      if (k % stride != 0 && k + 1 != c.samples.size()) continue;
      const auto& s = c.samples[k];
      t.push_back(rounded(s[0]));
      for (int d = 1; d <= 3; ++d) p.push_back(rounded(s[d], 1e3));
      r.push_back(rounded(s[4]));
    }
    std::ostringstream label;
    label << "commit " << i << " @ " << rounded(c.t0, 100) << " s (" << c.kind << ")";
    out.push_back({{"index", i},
                   {"label", label.str()},
                   {"kind", c.kind},
                   {"t0", c.t0},
                   {"discontinuity", c.discontinuity},
                   {"t", t},
                   {"p", p},
                   {"r", r}});
  }
  return out;
}

/** map_reveals.csv grouped by scan: scan times, cumulative voxel counts, voxel centres. */
json revealsJson(const fs::path& path, std::size_t maxReveals, std::size_t& total) {
  const auto rows = readCsv(path, "t,x,y,z");
  total = rows.size();
  json t = json::array(), count = json::array(), p = json::array();
  for (std::size_t i = 0; i < rows.size() && i < maxReveals; ++i) {
    const double ti = number(rows[i], 0, path);
    if (t.empty() || t.back().get<double>() != ti) {
      t.push_back(ti);
      count.push_back(i);
    }
    count.back() = i + 1;
    for (int k = 1; k <= 3; ++k) p.push_back(number(rows[i], k, path));
  }
  return {{"t", t}, {"count", count}, {"p", p}};
}

}  // namespace

FlyView readFlyView(const std::string& dir, std::size_t maxReveals, std::size_t maxTrajectorySamples) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw InputError(dir, "not a directory");
  FlyView view;
  const fs::path summaryPath = root / "fly.json";
  std::ifstream summaryFile(summaryPath);
  if (!summaryFile)
    throw InputError(summaryPath.string(), "no such file (not a `morphplan fly` output folder?)");
  json summary;
  try {
    summary = json::parse(summaryFile);
  } catch (const std::exception&) {
    throw InputError(summaryPath.string(), "not valid JSON");
  }
  if (!summary.is_object()) throw InputError(summaryPath.string(), "not a JSON object");
  json events = json::array();
  view.log = flightLog(root / "log.csv", events);
  std::size_t revealsTotal = 0;
  const json reveals = revealsJson(root / "map_reveals.csv", maxReveals, revealsTotal);
  view.timeline = {{"summary", summary},
                   {"events", events},
                   {"reveals", reveals},
                   {"reveals_total", revealsTotal},
                   {"trajectories", committedTrajectories(root / "committed.csv", maxTrajectorySamples)}};
  return view;
}

}  // namespace morphplan::app
