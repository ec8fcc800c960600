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
