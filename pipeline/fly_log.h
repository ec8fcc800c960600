#pragma once
// What a flight records (`morphplan fly --out DIR`): one row per control step (log.csv), every
// committed trajectory (committed.csv), the obstacle voxels each scan revealed
// (map_reveals.csv), and the summary (fly.json). Simulated time only in the CSVs, so two runs
// with one seed write the same bytes; wall-clock figures appear in fly.json only.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/trajectory.h"
#include "core/yaw_profile.h"

namespace morphplan {

struct FlightSummary;

/** One control step. */
struct FlightLogRow {
  double t = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  double r = 0.0;
  Eigen::Vector3d pRef = Eigen::Vector3d::Zero(), vRef = Eigen::Vector3d::Zero();
  double rRef = 0.0;
  /** Reference yaw, rad (in memory only: not a log.csv column). */
  double yawRef = 0.0;
  /** Events since the previous row, ';'-separated (replan, commit, replan_failed, unsafe,
   *  safe_stop, collision, goal_reached, ...); empty when none. */
  std::string events;
};

/** One committed trajectory. */
struct CommittedTrajectory {
  /** 0, 1, 2, ... in commit order. */
  int index = 0;
  /** Simulated time at which it took over, s (its local time 0). */
  double timeS = 0.0;
  /** "plan" or "safe_stop". */
  std::string kind;
  PiecewiseTrajectory trajectory;
  /** Largest jump of p, v, a, j, r, r' against the trajectory it replaced at the switch
   *  (stitchDiscontinuity); 0 for the first. */
  double discontinuity = 0.0;
};

/** A new heading reference (at a commit, or a rescan at rest); in memory only. */
struct HeadingChange {
  /** Simulated time of the switch, s, and where the profile's clock (its trajectory's) starts. */
  double timeS = 0.0, clockOffsetS = 0.0;
  YawProfile yaw;
};

/** The voxels one scan revealed as occupied. */
struct MapReveal {
  double timeS = 0.0;
  std::vector<Eigen::Vector3d> voxels;
};

/** Everything a flight records. */
struct FlightLog {
  std::vector<FlightLogRow> rows;
  std::vector<CommittedTrajectory> committed;
  std::vector<MapReveal> reveals;
  std::vector<HeadingChange> headings;
};

/** log.csv: t, p, v, q (w, x, y, z), r, reference p, v, r, events. */
std::string flightLogCsv(const FlightLog& log);
/** committed.csv: index, commit time, kind, discontinuity, then samples every `sampleDtS` of
 *  each trajectory (local t, global t, p, r). */
std::string committedCsv(const FlightLog& log, double sampleDtS = 0.05);
/** map_reveals.csv: one row per revealed voxel: scan time, x, y, z. */
std::string mapRevealsCsv(const FlightLog& log);
/** fly.json: the summary in the contract's keys, plus the run description in `meta`
 *  (pipeline, controller, sensor, seed, prior, disturbances, scene). */
nlohmann::json flightSummaryJson(const FlightSummary& summary, const nlohmann::json& meta);

}  // namespace morphplan
