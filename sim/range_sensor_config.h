#pragma once
// Settings of a simulated range sensor (configs/sensors/*.yaml): a depth camera, whose rays
// span a pinhole grid, or a spinning lidar. Every key is validated; a typo or a value out of
// range is an InputError naming the file and the key. docs/FLIGHT.md ("Sensors") lists the keys.
#include <Eigen/Core>
#include <optional>
#include <string>

namespace morphplan {

/** One range sensor's geometry, rate, noise, mount and faults. */
struct RangeSensorConfig {
  /** Which ray pattern the sensor casts. */
  enum class Kind { DepthCamera, Lidar };
  /** The file stem ("depth_camera"). */
  std::string name;
  /** The file it was loaded from (names it in later errors, e.g. a rate above the sim rate). */
  std::string sourcePath;
  /** Ray pattern (key `kind`: depth_camera or lidar). */
  Kind kind = Kind::DepthCamera;
  /** Scans per second (key rate_hz). */
  double rateHz = 15.0;
  /** Returns nearer than this are dropped (key min_range_m), m. */
  double minRangeM = 0.3;
  /** Rays end here (key max_range_m), m. */
  double maxRangeM = 6.0;
  /** Camera: horizontal field of view (below 180). Lidar: the swept azimuth (360 for a full
   *  revolution), degrees (key horizontal_fov_deg). */
  double horizontalFovDeg = 87.0;
  /** Camera: vertical field of view (below 180). Lidar: total elevation span of the beams
   *  (30 = +-15 deg, at most 180), degrees (key vertical_fov_deg). */
  double verticalFovDeg = 58.0;
  /** Rays across (key columns; for a lidar, per revolution). */
  int columns = 32;
  /** Rays down (camera key rows; lidar key beams). */
  int rows = 24;
  /** Standard deviation of the Gaussian range noise (key range_noise_std_m), m. */
  double rangeNoiseStdM = 0.0;
  /** Probability that a ray returns nothing (key dropout_probability). */
  double dropoutProbability = 0.0;
  /** Sensor origin in the body frame (key mount.offset_m), m. */
  Eigen::Vector3d mountOffset = Eigen::Vector3d::Zero();
  /** The sensor's boresight is body +x pitched down by this (key mount.pitch_deg), degrees. */
  double mountPitchDeg = 0.0;
  /** From this time on every scan is blind (key faults.blind_from_s), s. */
  std::optional<double> blindFromS;
};

/** Loads a sensor YAML; InputError "<file>.<key>: ..." (or "<file>: unknown key(s): ...") on
 *  every fault: unknown keys, missing required keys, max_range_m <= 0, min_range_m >= max_range_m,
 *  a field of view outside (0, 360] (pinhole camera: (0, 180)), columns or rows below 1,
 *  probabilities outside [0, 1], rate_hz <= 0. */
RangeSensorConfig loadRangeSensorConfig(const std::string& path);

/** InputError naming `<file>.rate_hz` when the sensor scans faster than the simulation steps
 *  (`simulationDtS`): a scan period shorter than one step cannot be honoured. */
void requireRateWithinSimulation(const RangeSensorConfig& config, double simulationDtS);

/** "depth_camera" or "lidar". */
std::string toString(RangeSensorConfig::Kind kind);

}  // namespace morphplan
