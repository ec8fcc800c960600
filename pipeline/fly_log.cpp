#include "pipeline/fly_log.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "pipeline/flight_loop.h"

namespace morphplan {
namespace {

/** Fixed-precision number (locale-free, so the bytes are the same everywhere). */
std::string num(double x, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

void vec(std::ostringstream& os, const Eigen::Vector3d& v) {
  os << ',' << num(v.x()) << ',' << num(v.y()) << ',' << num(v.z());
}

}  // namespace

std::string flightLogCsv(const FlightLog& log) {
  std::ostringstream os;
  os << "t,x,y,z,vx,vy,vz,qw,qx,qy,qz,r,x_ref,y_ref,z_ref,vx_ref,vy_ref,vz_ref,r_ref,events\n";
  for (const FlightLogRow& row : log.rows) {
    os << num(row.t, 3);
    vec(os, row.p);
    vec(os, row.v);
    os << ',' << num(row.q.w()) << ',' << num(row.q.x()) << ',' << num(row.q.y()) << ',' << num(row.q.z());
    os << ',' << num(row.r);
    vec(os, row.pRef);
    vec(os, row.vRef);
    os << ',' << num(row.rRef) << ',' << row.events << '\n';
  }
  return os.str();
}

std::string committedCsv(const FlightLog& log, double sampleDtS) {
  std::ostringstream os;
  os << "index,commit_t,kind,discontinuity,t_local,t,x,y,z,r\n";
  for (const CommittedTrajectory& c : log.committed) {
    const double T = c.trajectory.duration();
    const int n = std::max(1, static_cast<int>(std::ceil(T / sampleDtS - 1e-9)));
    for (int i = 0; i <= n; ++i) {
      const double u = std::min(T, i * sampleDtS);
      const Eigen::Vector4d s = c.trajectory.evaluate(u, 0);
      os << c.index << ',' << num(c.timeS, 3) << ',' << c.kind << ',' << num(c.discontinuity, 9) << ','
         << num(u, 3) << ',' << num(c.timeS + u, 3) << ',' << num(s(0)) << ',' << num(s(1)) << ','
         << num(s(2)) << ',' << num(s(3)) << '\n';
    }
  }
  return os.str();
}

std::string mapRevealsCsv(const FlightLog& log) {
  std::ostringstream os;
  os << "t,x,y,z\n";
  for (const MapReveal& r : log.reveals)
    for (const Eigen::Vector3d& v : r.voxels)
      os << num(r.timeS, 3) << ',' << num(v.x(), 4) << ',' << num(v.y(), 4) << ',' << num(v.z(), 4) << '\n';
  return os.str();
}

nlohmann::json flightSummaryJson(const FlightSummary& s, const nlohmann::json& meta) {
  nlohmann::json j = meta.is_object() ? meta : nlohmann::json::object();
  j["status"] = s.status;
  j["message"] = s.message;
  j["time_to_goal_s"] = s.timeToGoalS;
  j["path_length_m"] = s.pathLengthM;
  j["min_true_clearance_m"] = s.minTrueClearanceM;
  j["collisions"] = s.collisions;
  j["replans"] = s.replans;
  j["failed_replans"] = s.failedReplans;
  j["unsafe_replans"] = s.unsafeReplans;
  j["safe_stops"] = s.safeStops;
  j["scans"] = s.scans;
  j["replan_latency_s"] = {
      {"p50", s.replanLatencyP50S}, {"p95", s.replanLatencyP95S}, {"p99", s.replanLatencyP99S}};
  j["map_update_s"] = {{"p50", s.mapUpdateP50S}, {"p99", s.mapUpdateP99S}};
  j["max_stitch_discontinuity"] = s.maxStitchDiscontinuity;
  j["known_fraction"] = s.knownFraction;
  if (s.firstCollision) {
    const TruthCollision& c = *s.firstCollision;
    j["first_collision"] = {{"t", c.timeS},
                            {"position", {c.position.x(), c.position.y(), c.position.z()}},
                            {"radius", c.radius},
                            {"payload", c.payload}};
  }
  return j;
}

}  // namespace morphplan
