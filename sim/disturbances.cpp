#include "sim/disturbances.h"

#include "core/errors.h"

namespace morphplan {

std::string toString(RadiusKnowledge k) {
  switch (k) {
    case RadiusKnowledge::Actual: return "actual";
    case RadiusKnowledge::Lagged: return "lagged";
    case RadiusKnowledge::Nominal: return "nominal";
  }
  return "actual";
}

namespace {

// The sections of sim/imu_errors.h: accelerometer bias and rotor vibration.
void readImuErrors(const Params& p, DisturbanceSettings& d) {
  if (p.has("accelerometer_bias")) {
    const Params c = p.child("accelerometer_bias");
    d.accelBiasEnabled = c.getBool("enabled", true);
    d.accelBiasInitial = c.getVector3("initial_mps2", Eigen::Vector3d::Zero());
    d.accelBiasRandomWalk = c.getPositive("random_walk_mps2_per_sqrt_s", 0.0, true);
    c.finish();
  }
  if (p.has("vibration")) {
    const Params c = p.child("vibration");
    d.vibrationEnabled = c.getBool("enabled", true);
    d.vibrationFrequency = c.has("frequency_hz") ? c.getPositive("frequency_hz", 0.0) : 0.0;
    d.vibrationBandwidth = c.getPositive("bandwidth_hz", d.vibrationBandwidth);
    d.vibrationAccelStd = c.getPositive("accelerometer_std_mps2", 0.0, true);
    d.vibrationGyroStd = c.getPositive("gyro_std_radps", 0.0, true);
    d.accelLowpass = c.getPositive("accelerometer_lowpass_hz", 0.0, true);
    d.gyroLowpass = c.getPositive("gyro_lowpass_hz", 0.0, true);
    if (d.vibrationFrequency > 0.0 && d.vibrationBandwidth >= 2.0 * d.vibrationFrequency)
      throw InputError(c.context() + ".bandwidth_hz", "must be below twice frequency_hz");
    c.finish();
  }
}

}  // namespace

DisturbanceSettings disturbancesFromParams(const Params& p) {
  DisturbanceSettings d;
  if (p.has("drag")) {
    const Params c = p.child("drag");
    d.dragEnabled = c.getBool("enabled", true);
    d.dragLinear = c.getPositive("linear_n_per_mps", 0.0, true);
    d.dragQuadratic = c.getPositive("quadratic_n_per_mps2", 0.0, true);
    c.finish();
  }
  if (p.has("morphing")) {
    const Params c = p.child("morphing");
    const std::string k = c.getChoice("controller_model", "actual", {"actual", "lagged", "nominal"});
    d.radiusKnowledge = k == "lagged"    ? RadiusKnowledge::Lagged
                        : k == "nominal" ? RadiusKnowledge::Nominal
                                         : RadiusKnowledge::Actual;
    d.modelLagSeconds = c.getPositive("model_lag_s", 0.0, true);
    d.overlapThrustLoss = c.getPositive("overlap_thrust_loss", 0.0, true);
    if (d.overlapThrustLoss >= 1.0) throw InputError(c.context() + ".overlap_thrust_loss", "must be below 1");
    d.overlapOnsetRadius = c.getPositive("overlap_onset_radius_m", 0.0, true);
    d.inertiaRateTorque = c.getBool("inertia_rate_torque", true);
    c.finish();
  }
  if (p.has("rotors")) {
    const Params c = p.child("rotors");
    d.thrustScale = c.getPositive("thrust_scale", 1.0);
    d.rotorTimeConstantScale = c.getPositive("time_constant_scale", 1.0);
    c.finish();
  }
  if (p.has("actuation")) {
    const Params c = p.child("actuation");
    d.actuationDelay = c.getPositive("delay_s", 0.0, true);
    if (d.actuationDelay > 1.0) throw InputError(c.context() + ".delay_s", "must be at most 1 s");
    c.finish();
  }
  if (p.has("payload")) {
    const Params c = p.child("payload");
    d.payloadEnabled = c.getBool("enabled", true);
    d.graspTime = c.getPositive("grasp_time_s", 0.0, true);
    d.payloadKnownToController = c.getBool("known_to_controller", false);
    d.payload.shape = parsePayloadShape(c.getString("shape", "box"), c.context() + ".shape");
    d.payload.mass = c.getPositive("mass_kg", d.payload.mass);
    d.payload.size = c.getVector3("size_m", d.payload.size);
    d.payload.offset = c.getVector3("offset_m", d.payload.offset);
    d.payload.validate(c.context());
    c.finish();
  }
  if (p.has("wind")) {
    const Params c = p.child("wind");
    d.windEnabled = c.getBool("enabled", true);
    d.windMeanForce = c.getVector3("mean_force_n", Eigen::Vector3d::Zero());
    d.gustStd = c.getPositive("gust_std_n", 0.0, true);
    d.gustTimeConstant = c.getPositive("gust_time_constant_s", 0.5);
    c.finish();
  }
  if (p.has("external_torque")) {
    const Params c = p.child("external_torque");
    d.torqueEnabled = c.getBool("enabled", true);
    d.externalTorque = c.getVector3("torque_nm", Eigen::Vector3d::Zero());
    d.torqueStart = c.getPositive("start_s", 0.0, true);
    d.torqueEnd = c.has("end_s") ? c.getPositive("end_s", 0.0, true) : d.torqueEnd;
    if (d.torqueEnd <= d.torqueStart) throw InputError(c.context() + ".end_s", "must be after start_s");
    c.finish();
  }
  if (p.has("imu_noise")) {
    const Params c = p.child("imu_noise");
    d.imuNoiseEnabled = c.getBool("enabled", true);
    d.positionNoise = c.getPositive("position_std_m", 0.0, true);
    d.velocityNoise = c.getPositive("velocity_std_mps", 0.0, true);
    d.attitudeNoise = c.getPositive("attitude_std_rad", 0.0, true);
    d.gyroNoise = c.getPositive("gyro_std_radps", 0.0, true);
    d.accelerometerNoise = c.getPositive("accelerometer_std_mps2", 0.0, true);
    d.angularAccelerationNoise = c.getPositive("angular_acceleration_std_radps2", 0.0, true);
    c.finish();
  }
  readImuErrors(p, d);
  p.finish();
  return d;
}

DisturbanceSettings loadDisturbances(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  if (root && !root.IsNull() && !root.IsMap())
    throw InputError(path, "expected a mapping of disturbance sections");
  return disturbancesFromParams(Params(root, path));
}

}  // namespace morphplan
