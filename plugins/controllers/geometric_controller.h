#pragma once
// `geometric`: the SE(3) tracking controller of Lee, Leok and McClamroch (CDC 2010), written
// for z up, as an independent peer of the NMPC controllers. J and H_k follow the radius.
#include "core/params.h"
#include "plugins/api/controller.h"
#include "plugins/controllers/flat_reference.h"

namespace morphplan {

/** Gains, scaled by the current mass and inertia so they stay meaningful while morphing. */
struct GeometricSettings {
  /** k_x = m * positionGain, 1/s^2. */
  double positionGain = 16.0;
  /** k_v = m * velocityGain, 1/s. */
  double velocityGain = 5.6;
  /** k_R = J * attitudeGain, 1/s^2. */
  double attitudeGain = 144.0;
  /** k_Omega = J * rateGain, 1/s. */
  double rateGain = 21.6;
  double rateHz = 100.0;
};

/** Reads the geometric controller keys; does not call finish(). */
GeometricSettings readGeometricSettings(const Params& params);

/** The `geometric` controller. */
class GeometricController : public Controller {
 public:
  explicit GeometricController(GeometricSettings settings) : settings_(settings) {}
  void reset(RobotModelPtr robot, const std::optional<Payload>& payload,
             const PiecewiseTrajectory& reference) override;
  Eigen::Vector4d computeThrusts(const ControllerInput& input) override;
  /** Swaps the reference; nothing else to keep. */
  bool replaceReference(const PiecewiseTrajectory& reference) override;
  bool setYawProfile(const YawProfile& yaw) override;
  double period() const override { return 1.0 / settings_.rateHz; }

 private:
  GeometricSettings settings_;
  RobotModelPtr robot_;
  std::optional<Payload> payload_;
  FlatReference reference_;
};

}  // namespace morphplan
