#pragma once
// A constant-velocity Kalman filter on a 3-D point (a tracked obstacle's centre): state
// [position; velocity], white-noise acceleration process model, position measurements with
// isotropic noise. Used by ObstacleTracker (pipeline/obstacle_tracker.h).
#include <Eigen/Core>

namespace morphplan {

/** Noise settings of ConstantVelocityFilter. */
struct ConstantVelocityNoise {
  /** Spectral density of the white-noise acceleration, m^2/s^3 (per axis). */
  double accelerationPsd = 0.05;
  /** Standard deviation of one position measurement, m (per axis). */
  double measurementStdM = 0.1;
  /** Standard deviation of the velocity before any is observed, m/s (per axis). */
  double initialVelocityStdMps = 2.0;
};

/** The filter: state x = [p; v] at time timeS(), covariance P (6 x 6). */
class ConstantVelocityFilter {
 public:
  /** Starts at the measured position `z` at `timeS`, at rest with the initial velocity spread. */
  ConstantVelocityFilter(const Eigen::Vector3d& z, double timeS, const ConstantVelocityNoise& noise);

  /** Moves the state to `timeS` (>= timeS(); earlier times are ignored). */
  void predictTo(double timeS);
  /** Predicts to `timeS`, then fuses the position measurement `z`. */
  void update(const Eigen::Vector3d& z, double timeS);

  /** Reflects the state in the plane x[axis] = plane (a bounce off a wall): the position
   *  mirrored, that velocity component and its covariance terms negated. */
  void mirror(int axis, double plane);
  /** Time of the state, s. */
  double timeS() const { return time_; }
  /** Estimated position, m. */
  Eigen::Vector3d position() const { return x_.head<3>(); }
  /** Estimated velocity, m/s. */
  Eigen::Vector3d velocity() const { return x_.tail<3>(); }
  /** Full covariance. */
  const Eigen::Matrix<double, 6, 6>& covariance() const { return P_; }
  /** Covariance of the position predicted `dtS` after timeS() (without changing the state). */
  Eigen::Matrix3d positionCovarianceAfter(double dtS) const;
  /** The standard deviation of the position `dtS` ahead along its worst direction (the square
   *  root of the covariance's largest eigenvalue), m. */
  double positionStdAfter(double dtS) const;

 private:
  Eigen::Matrix<double, 6, 6> propagated(double dtS) const;

  ConstantVelocityNoise noise_;
  double time_;
  Eigen::Matrix<double, 6, 1> x_;
  Eigen::Matrix<double, 6, 6> P_;
};

}  // namespace morphplan
