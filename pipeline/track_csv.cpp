#include "pipeline/track_csv.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"

namespace morphplan {

std::string trackCsv(const ClosedLoopResult& result, const std::string& controllerName) {
  std::ostringstream os;
  os << std::setprecision(9);
  os << "t,controller,p_ref_x,p_ref_y,p_ref_z,p_x,p_y,p_z,v_ref_x,v_ref_y,v_ref_z,v_x,v_y,v_z,"
        "q_ref_w,q_ref_x,q_ref_y,q_ref_z,q_w,q_x,q_y,q_z,r_ref,r,thrust_1,thrust_2,thrust_3,thrust_4,"
        "f_ext_est_x,f_ext_est_y,f_ext_est_z,f_dist_x,f_dist_y,f_dist_z,pos_error\n";
  for (const TrackRow& r : result.rows) {
    os << r.t << ',' << controllerName;
    auto v3 = [&](const Eigen::Vector3d& v) { os << ',' << v.x() << ',' << v.y() << ',' << v.z(); };
    auto q4 = [&](const Eigen::Quaterniond& q) {
      os << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z();
    };
    v3(r.pRef);
    v3(r.p);
    v3(r.vRef);
    v3(r.v);
    q4(r.qRef);
    q4(r.q);
    os << ',' << r.rRef << ',' << r.r;
    for (int i = 0; i < 4; ++i) os << ',' << r.thrusts(i);
    v3(r.forceEstimate);
    v3(r.forceTrue);
    os << ',' << (r.p - r.pRef).norm() << '\n';
  }
  return os.str();
}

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

namespace {

std::string lowerCase(const std::string& text) {
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

// Column indices of a log's header (-1: absent).
struct TrackColumns {
  int t = -1, controller = -1, ref[3] = {-1, -1, -1}, act[3] = {-1, -1, -1}, rRef = -1, rAct = -1;
};

TrackColumns findColumns(const std::vector<std::string>& header, const std::string& path) {
  TrackColumns c;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    const std::string lower = lowerCase(header[i]);
    if (lower == "t" || lower == "time" || lower == "t_s" || lower == "time_s") {
      if (c.t < 0) c.t = i;
      continue;
    }
    if (lower == "controller" || lower == "controller_name") {
      c.controller = i;
      continue;
    }
    char which;
    std::string quantity;
    classifyTrackColumn(header[i], which, quantity);
    int* pos = which == 'r' ? c.ref : c.act;
    for (int k = 0; k < 3; ++k)
      if (quantity == std::string(1, "xyz"[k]) && pos[k] < 0) pos[k] = i;
    if (quantity == "r" && which == 'r' && c.rRef < 0) c.rRef = i;
    if (quantity == "r" && which == 'a' && c.rAct < 0) c.rAct = i;
  }
  if (c.t < 0) throw InputError(path, "tracking log has no time column 't'");
  std::string columns;
  for (const auto& h : header) columns += (columns.empty() ? "" : ", ") + h;
  for (int k = 0; k < 3; ++k)
    if (c.ref[k] < 0 || c.act[k] < 0)
      throw InputError(path, std::string("tracking log lacks a reference or actual '") + "xyz"[k] +
                                 "' position column (columns: " + columns + ")");
  return c;
}

// One data row's cells, read as numbers with the file and line in every error.
class RowReader {
 public:
  RowReader(const std::vector<std::string>& cells, const std::vector<std::string>& header,
            const std::string& path, std::size_t lineNo)
      : cells_(cells), header_(header), path_(path), lineNo_(lineNo) {}

  double number(int col) const {
    if (col < 0 || col >= static_cast<int>(cells_.size()))
      throw InputError(path_, "line " + std::to_string(lineNo_) + ": missing column");
    try {
      std::size_t used = 0;
      const double v = std::stod(cells_[col], &used);
      if (used != cells_[col].size()) throw std::invalid_argument("trailing");
      return v;
    } catch (const std::exception&) {
      if (cells_[col] == "nan" || cells_[col] == "NaN") return std::nan("");
      throw InputError(path_, "line " + std::to_string(lineNo_) + ": '" + cells_[col] + "' in column '" +
                                  header_[col] + "' is not a number");
    }
  }

 private:
  const std::vector<std::string>& cells_;
  const std::vector<std::string>& header_;
  const std::string& path_;
  std::size_t lineNo_;
};

}  // namespace

void classifyTrackColumn(const std::string& name, char& which, std::string& quantity) {
  std::vector<std::string> tokens;
  std::string token;
  for (char c : lowerCase(name) + "_") {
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

TrackLog readTrackCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read tracking log");
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  const std::vector<std::string> header = splitCsvLine(line);
  const TrackColumns col = findColumns(header, path);
  TrackLog log;
  std::map<std::string, std::size_t> index;  // controller -> series
  const std::string fallbackName = std::filesystem::path(path).stem().string();
  std::size_t lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line == "\r") continue;
    const auto cells = splitCsvLine(line);
    const RowReader row(cells, header, path, lineNo);
    const std::string name = col.controller >= 0 && col.controller < static_cast<int>(cells.size()) &&
                                     !cells[col.controller].empty()
                                 ? cells[col.controller]
                                 : fallbackName;
    const auto [it, added] = index.emplace(name, log.series.size());
    if (added) {
      log.series.emplace_back();
      log.series.back().controller = name;
    }
    TrackSeries& s = log.series[it->second];
    s.t.push_back(row.number(col.t));
    Eigen::Vector3d ref, act;
    for (int k = 0; k < 3; ++k) {
      ref[k] = row.number(col.ref[k]);
      act[k] = row.number(col.act[k]);
      s.ref.push_back(ref[k]);
      s.act.push_back(act[k]);
    }
    s.err.push_back((act - ref).norm());
    if (col.rRef >= 0) s.rRef.push_back(row.number(col.rRef));
    if (col.rAct >= 0) s.rAct.push_back(row.number(col.rAct));
  }
  if (log.series.empty()) throw InputError(path, "tracking log has no rows");
  return log;
}

}  // namespace morphplan
