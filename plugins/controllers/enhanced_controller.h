#pragma once
// `nmpc_enhanced`, the paper's controller (Sec. IV-C): the baseline NMPC plus
//  (1) a lightweight external-force estimate F_ext = m a_f - m g - F_f z_B (Eq. 15) from the
//      filtered measured acceleration and the filtered rotor-state thrust, compensated in the
//      collective thrust F_des = || F_u z_B - F_ext || (Eq. 16);
//  (2) INDI torque tau = tau_f + J (omega_dot_d - omega_dot_f) with
//      omega_dot_d = J^-1 (tau_u - omega x J omega), J = J(r) (Eq. 17);
//  (3) rotor thrusts t = H_k(r)^-1 [F_des; tau_INDI] (Eq. 18).
// Thrust can only act along z_B, so Eq. 16 compensates the part of F_ext along z_B (to first
// order); the part normal to z_B needs a tilt, which the NMPC plans when `lateral_force_in_model`
// puts that part into its prediction model (then Eq. 16 reduces to F_u - z_B . F_ext, so no
// component is compensated twice). See docs/CONTROL.md.
#include "plugins/controllers/low_pass_filter.h"
#include "plugins/controllers/nmpc_controller.h"

namespace morphplan {

/** Settings of the enhanced controller beyond the NMPC ones. */
struct EnhancedSettings {
  NmpcSettings nmpc;
  /** Cut-off of the acceleration and thrust filters of the force estimate, Hz. */
  double accelerationCutoffHz = 10.0;
  /** Cut-off of the angular-acceleration and torque filters of INDI, Hz. */
  double angularCutoffHz = 20.0;
  bool forceCompensation = true;
  bool lateralForceInModel = true;
  bool indi = true;
  /** Bound on |F_ext| as a multiple of the weight m g (guards the estimate against glitches). */
  double maxForceRatio = 0.5;
};

/** Reads the enhanced keys (NMPC keys included); does not call finish(). */
EnhancedSettings readEnhancedSettings(const Params& params);

/** The `nmpc_enhanced` controller. */
class EnhancedController : public Controller {
 public:
  explicit EnhancedController(EnhancedSettings settings);
  void reset(RobotModelPtr robot, const std::optional<Payload>& payload,
             const PiecewiseTrajectory& reference) override;
  Eigen::Vector4d computeThrusts(const ControllerInput& input) override;
  /** Swaps the reference, keeping the filters, the force estimate and the NMPC warm start. */
  bool replaceReference(const PiecewiseTrajectory& reference) override;
  bool setYawProfile(const YawProfile& yaw) override {
    core_.setYawProfile(yaw);
    return true;
  }
  double period() const override { return 1.0 / settings_.nmpc.rateHz; }
  Eigen::Vector3d externalForceEstimate() const override { return force_; }
  /** Last INDI torque command, N m. */
  const Eigen::Vector3d& indiTorque() const { return tauIndi_; }

 private:
  EnhancedSettings settings_;
  NmpcCore core_;
  LowPassFilter<3> accelFilter_, angAccelFilter_;
  LowPassFilter<3> thrustForceFilter_;
  LowPassFilter<4> thrustTorqueFilter_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tauIndi_ = Eigen::Vector3d::Zero();
};

}  // namespace morphplan
