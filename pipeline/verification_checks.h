#pragma once
// The named checks of the trajectory verification (trajectory_verifier.h), one function each, in
// one table the verifier iterates: a new check is one entry. The names are the `failedCheck`
// strings of VerificationResult, which the plan pipeline and the plan JSON use.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "collision/fcl_checker.h"
#include "core/trajectory.h"
#include "pipeline/sweep_bound.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

struct VerificationOptions;

/** What every check reads. */
struct VerificationInput {
  const PlanningProblem& problem;
  const PiecewiseTrajectory& trajectory;
  const VerificationOptions& options;
};

/** A dense sample of the trajectory: time, state (x, y, z, r) and its first two derivatives. */
struct TrajectorySample {
  double t = 0.0;
  Eigen::Vector4d s = Eigen::Vector4d::Zero(), v = Eigen::Vector4d::Zero(), a = Eigen::Vector4d::Zero();
};

/** Where a whole-trajectory check failed and why. */
struct CheckFailure {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::string detail;
};

/** Runs once on the whole trajectory, before it is sampled; the failure, or nullopt. */
using TrajectoryCheckFn = std::optional<CheckFailure> (*)(const VerificationInput& input);
/** Runs on every dense sample in time order; false (with `detail`) when the sample fails. */
using SampleCheckFn = bool (*)(const VerificationInput& input, const TrajectorySample& sample,
                               std::string& detail);
/** Runs at the first pose where the checker's whole shape collides (the grouped FCL search of
 *  grouped_collision_search.h finds it; every pose check tests a part of that shape, so the
 *  shape colliding is their union) and names the part: false (with `detail`) when it collides. */
using PoseCheckFn = bool (*)(const FclCollisionChecker& checker, const BodyPose& pose, std::string& detail);

/** The poses the collision checks cleared, in time order (trajectory time), with the bound on how
 *  far any body point moves from pose j to pose j + 1 (sweep_bound.h; 0 after the last). */
struct CheckedPoses {
  const std::vector<double>& times;
  const std::vector<BodyPose>& poses;
  const std::vector<double>& sweeps;
  /** The body's reach for sweep bounds on finer intervals. */
  SweptBody body;
};

/** Runs once on the checked poses against the scene's moving obstacles (at scene time
 *  problem.startTimeS + t); the earliest failure, or nullopt. */
using MovingCheckFn = std::optional<CheckFailure> (*)(const VerificationInput& input,
                                                      const CheckedPoses& poses);

/** One named check. */
struct VerificationCheck {
  /** The `failedCheck` string. */
  const char* name;
  /** The check; its type says when it runs. */
  std::variant<TrajectoryCheckFn, SampleCheckFn, PoseCheckFn, MovingCheckFn> run;
};

/** Every check in the order that decides which failure is reported: the whole-trajectory
 *  checks first (in table order), then along the samples the earliest failing sample, where a
 *  sample's checks (in table order) come before its pose's collision checks (in table order),
 *  and a static collision before a moving-obstacle contact at the same time:
 *  "empty", "endpoint", "max_vel", "max_acc", "radius_range", "max_radius_rate",
 *  "max_radius_acc", "payload_collision", "collision", "moving_obstacles". */
const std::vector<VerificationCheck>& verificationChecks();

/** The names of verificationChecks(), in order. */
std::vector<std::string> verificationCheckNames();

}  // namespace morphplan
