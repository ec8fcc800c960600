#pragma once
// The baseline NMPC controller ("previous work"): paper Eq. 14 over the 13-state model with
// inputs [F, tau], solved by box-DDP in real-time iteration at 100 Hz; rotor thrusts from
// [F, tau] through H_k(r)^-1 (clamped). NmpcCore is shared with the enhanced controller.
#include <optional>

#include "core/params.h"
#include "plugins/api/controller.h"
#include "plugins/controllers/flat_reference.h"
#include "plugins/controllers/nmpc_solver.h"

namespace morphplan {

/** NMPC parameters (keys in docs/CONTROL.md). */
struct NmpcSettings {
  int horizon = 20;
  double stepSeconds = 0.05;
  NmpcWeights weights;
  double rateHz = 100.0;
  /** DDP iterations per control step (1 = real-time iteration). */
  int iterationsPerStep = 1;
  /** Iterations at the first step (cold start). */
  int initialIterations = 10;
  /** Wall-clock budget of one control step (reference sampling + solve), s; 0 = iteration caps
   *  only (the default: tracking stays reproducible). When it runs out the solver stops with
   *  NmpcSolveStatus::Timeout and u_0 of the last accepted iterate is applied: the previous
   *  solution shifted by one control period if no iteration finished [time_budget_s]. */
  double timeBudgetS = 0.0;
};

/** Reads and validates the NMPC keys from `params` (does not call finish()). */
NmpcSettings readNmpcSettings(const Params& params);

/** The robot as the controller models it at one radius. */
struct ControllerPlant {
  MassProperties mass;
  Eigen::Matrix4d allocation = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d allocationInverse = Eigen::Matrix4d::Identity();
  NmpcInput inputMin = NmpcInput::Zero(), inputMax = NmpcInput::Zero();
  double minRotorThrust = 0.0, maxRotorThrust = 0.0;
  /** Rotor thrusts for a wrench [F, tau]: H^-1 u clamped into the rotor limits. */
  Eigen::Vector4d thrustsFor(const NmpcInput& wrench) const;
};

/** NMPC machinery shared by `nmpc` and `nmpc_enhanced`. */
class NmpcCore {
 public:
  explicit NmpcCore(NmpcSettings settings);
  /** Stores the robot, payload and reference; drops the warm start. */
  void reset(RobotModelPtr robot, const std::optional<Payload>& payload,
             const PiecewiseTrajectory& reference);
  /** Replaces the reference only (keeps the warm start). */
  void replaceReference(const PiecewiseTrajectory& reference) { reference_ = FlatReference(reference); }
  /** The heading along the present reference (keeps the warm start). */
  void setYawProfile(const YawProfile& yaw) { reference_ = FlatReference(reference_.trajectory(), yaw); }
  /** Model of the robot at radius r (mass properties with the known payload, H_k, input bounds). */
  ControllerPlant plantAt(double r) const;
  /** One NMPC step from the measured state; `modelForce` is a known external force (world) held
   *  constant over the horizon. Returns u_0 = [F_u, tau_u]. */
  NmpcInput solve(const ControllerInput& input, const ControllerPlant& plant,
                  const Eigen::Vector3d& modelForce = Eigen::Vector3d::Zero());
  const NmpcSettings& settings() const { return settings_; }
  const NmpcSolveStats& lastStats() const { return stats_; }
  const FlatReference& reference() const { return reference_; }
  const NmpcSolver& solver() const { return solver_; }

 private:
  NmpcSettings settings_;
  RobotModelPtr robot_;
  std::optional<Payload> payload_;
  FlatReference reference_;
  NmpcSolver solver_;
  NmpcProblem problem_;
  bool warm_ = false;
  NmpcSolveStats stats_;
};

/** The `nmpc` controller. */
class NmpcController : public Controller {
 public:
  explicit NmpcController(NmpcSettings settings) : core_(std::move(settings)) {}
  void reset(RobotModelPtr robot, const std::optional<Payload>& payload,
             const PiecewiseTrajectory& reference) override;
  Eigen::Vector4d computeThrusts(const ControllerInput& input) override;
  /** Swaps the reference, keeping the warm start (the new reference is stitched onto the old). */
  bool replaceReference(const PiecewiseTrajectory& reference) override;
  bool setYawProfile(const YawProfile& yaw) override {
    core_.setYawProfile(yaw);
    return true;
  }
  double period() const override { return 1.0 / core_.settings().rateHz; }
  const NmpcCore& core() const { return core_; }

 private:
  NmpcCore core_;
};

}  // namespace morphplan
