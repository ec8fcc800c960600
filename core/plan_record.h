#pragma once
// The plan JSON (docs/CONTRACT.md, "Plan JSON"): what `morphplan plan` writes and `track`,
// `view` and the benchmarks read back.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/frontend_result.h"
#include "core/payload.h"
#include "core/stage_timings.h"
#include "core/trajectory.h"

namespace morphplan {

/** Start or goal as planned (the scene's or the one given with --start/--goal). */
struct PlanEndpoint {
  /** Position, m. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** Radius at the endpoint, m. */
  double radius = 0.0;
};

/** Everything a plan JSON holds. */
struct PlanRecord {
  /** "success" or the failure status (see PlanStatus). */
  PlanStatus status = PlanStatus::NoPath;
  /** Failure detail: which check failed and where (empty on success). */
  std::string message;
  /** Front-end, optimizer and their parameters as used (free-form JSON). */
  nlohmann::json pipeline = nlohmann::json::object();
  std::uint64_t seed = 1;
  /** Scene source path and name, and its bounds (so `view` can check it was given the right map). */
  std::string scenePath, sceneName;
  Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero(), boundsMax = Eigen::Vector3d::Zero();
  /** Start and goal used (written into `scene` when known). */
  std::optional<PlanEndpoint> start, goal;
  /** Radius mode the plan was made in ("adaptive", "max_size", ...). */
  std::string radiusMode = "adaptive";
  /** Payload carried (post-grasp plans). */
  std::optional<Payload> payload;
  /** The front-end's path and statistics. */
  FrontEndResult frontend;
  /** Metrics by contract name: pce, rce, sorr, time_cost, total_cost, energy_kj, duration_s,
   *  min_clearance_m, max_speed, max_acc, frontend_time_s, optimizer_time_s, verify_time_s. */
  std::map<std::string, double> metrics;
  /** Optimised trajectory (empty for --frontend-only or failed plans). */
  PiecewiseTrajectory trajectory;
  /** Yaw used for the attitude samples, rad. */
  double yaw = 0.0;
  /** The run stopped after the front-end (`--frontend-only`; written only when true). */
  bool frontendOnly = false;
  /** Optimizer attempts made (0 with --frontend-only or a front-end failure). */
  int attempts = 0;
  /** Whole planning run wall time, s. */
  double wallTimeS = 0.0;
  /** Time per stage (written as `timings` when present). */
  std::optional<StageTimings> timings;
};

/** Serialises a plan, with `trajectory.samples` at `sampleRate` Hz (contract: 100). */
nlohmann::json toJson(const PlanRecord& plan, double sampleRate = 100.0);
/** The plan JSON's `timings` object: `<stage>_time_s` per stage of StageTimings::entries(). */
nlohmann::json toJson(const StageTimings& timings);
/** Serialises a front-end result (waypoints [t, x, y, z, r] and statistics). */
nlohmann::json toJson(const FrontEndResult& result);
/** Reads a plan JSON file; InputError naming the file and key when it is missing or malformed
 *  (samples are not read back: the pieces are the trajectory). Only `status` and
 *  `trajectory.pieces` are required, so a hand-written plan can be tracked; every other key is
 *  optional but checked when present. Metrics written as null (non-finite) read back as NaN. */
PlanRecord readPlanFile(const std::string& path);
/** Parses a status string ("success", "no_path", ...); InputError otherwise. */
PlanStatus parsePlanStatus(const std::string& text, const std::string& where);

}  // namespace morphplan
