#pragma once
// The controller concept: rotor thrusts from the measured state and the reference trajectory.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "core/controller_input.h"
#include "core/payload.h"
#include "core/robot_model.h"
#include "core/trajectory.h"
#include "core/vehicle_state.h"
#include "core/yaw_profile.h"

namespace morphplan {

/** A registered controller. */
class Controller {
 public:
  virtual ~Controller() = default;
  /** Prepares for a run with this robot, payload and reference. */
  virtual void reset(RobotModelPtr robot, const std::optional<Payload>& payload,
                     const PiecewiseTrajectory& reference) = 0;
  /** Rotor thrust commands, N. */
  virtual Eigen::Vector4d computeThrusts(const ControllerInput& input) = 0;
  /** Control period, s (e.g. 0.01 for 100 Hz). */
  virtual double period() const = 0;
  /** Replaces the reference in flight (a receding-horizon replan stitched onto the old one),
   *  keeping the controller's internal state (filters, estimates, warm starts). Returns false
   *  when the controller cannot; the caller then calls reset(). */
  virtual bool replaceReference(const PiecewiseTrajectory& reference) {
    (void)reference;
    return false;
  }
  /** Sets the heading along the present reference (on its clock) until the next reset() or
   *  replaceReference(), which go back to yaw 0. Returns false when the controller cannot
   *  follow a heading; the caller must then fly at yaw 0. */
  virtual bool setYawProfile(const YawProfile& yaw) {
    (void)yaw;
    return false;
  }
  /** Estimated external force, N (zero for controllers without an estimator). */
  virtual Eigen::Vector3d externalForceEstimate() const { return Eigen::Vector3d::Zero(); }
};

/** Unique ownership of a controller instance. */
using ControllerPtr = std::unique_ptr<Controller>;

}  // namespace morphplan
