#include "sim/range_sensor_config.h"

#include <filesystem>
#include <sstream>

#include "core/errors.h"
#include "core/params.h"

namespace morphplan {

std::string toString(RangeSensorConfig::Kind kind) {
  return kind == RangeSensorConfig::Kind::Lidar ? "lidar" : "depth_camera";
}

namespace {

// A key without a sensible default (the geometry) must be written out.
void requireKey(const Params& p, const std::string& key) {
  if (!p.has(key)) throw InputError(p.context() + "." + key, "missing (required)");
}

double requiredPositive(const Params& p, const std::string& key) {
  requireKey(p, key);
  return p.getPositive(key, 0.0);
}

// An angle in (0, hi] (or (0, hi) when the upper end is excluded), degrees.
double fovDeg(const Params& p, const std::string& key, double fallback, double hi, bool hiIncluded) {
  const double v = p.getDouble(key, fallback);
  if (v <= 0.0 || v > hi || (!hiIncluded && v == hi)) {
    std::ostringstream os;
    os << "must lie in (0, " << hi << (hiIncluded ? "]" : ")") << " deg, got " << v;
    throw InputError(p.context() + "." + key, os.str());
  }
  return v;
}

double probability(const Params& p, const std::string& key) {
  const double v = p.getDouble(key, 0.0);
  if (v < 0.0 || v > 1.0) {
    std::ostringstream os;
    os << "must lie in [0, 1], got " << v;
    throw InputError(p.context() + "." + key, os.str());
  }
  return v;
}

// The ray pattern: a pinhole grid (both angles below 180 deg, where tan is finite) or a lidar
// (beams over an elevation span, columns over the swept azimuth).
void readPattern(const Params& p, RangeSensorConfig& c) {
  constexpr int kMaxRays = 1 << 20;  // a bound on the pattern, so a typo cannot exhaust memory
  const bool lidar = c.kind == RangeSensorConfig::Kind::Lidar;
  if (!lidar) requireKey(p, "horizontal_fov_deg");
  requireKey(p, "vertical_fov_deg");
  requireKey(p, "columns");
  const std::string rowsKey = lidar ? "beams" : "rows";
  requireKey(p, rowsKey);
  c.horizontalFovDeg = fovDeg(p, "horizontal_fov_deg", 360.0, lidar ? 360.0 : 180.0, lidar);
  c.verticalFovDeg = fovDeg(p, "vertical_fov_deg", 0.0, 180.0, lidar);
  c.columns = p.getInt("columns", 1, 1, kMaxRays);
  c.rows = p.getInt(rowsKey, 1, 1, kMaxRays);
  if (static_cast<long long>(c.columns) * c.rows > kMaxRays) {
    std::ostringstream os;
    os << "columns x " << rowsKey << " must be at most " << kMaxRays << " rays";
    throw InputError(p.context() + "." + rowsKey, os.str());
  }
}

void readMountAndFaults(const Params& p, RangeSensorConfig& c) {
  if (p.has("mount")) {
    const Params m = p.child("mount");
    c.mountOffset = m.getVector3("offset_m", c.mountOffset);
    c.mountPitchDeg = m.getDouble("pitch_deg", 0.0);
    if (c.mountPitchDeg < -90.0 || c.mountPitchDeg > 90.0)
      throw InputError(m.context() + ".pitch_deg", "must lie in [-90, 90] deg");
    m.finish();
  }
  if (p.has("faults")) {
    const Params f = p.child("faults");
    if (f.has("blind_from_s")) c.blindFromS = f.getPositive("blind_from_s", 0.0, true);
    f.finish();
  }
}

}  // namespace

RangeSensorConfig loadRangeSensorConfig(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  if (!root.IsMap()) throw InputError(path, "expected a mapping of sensor settings");
  const Params p(root, path);
  RangeSensorConfig c;
  c.name = std::filesystem::path(path).stem().string();
  c.sourcePath = path;
  requireKey(p, "kind");
  c.kind = p.getChoice("kind", "depth_camera", {"depth_camera", "lidar"}) == "lidar"
               ? RangeSensorConfig::Kind::Lidar
               : RangeSensorConfig::Kind::DepthCamera;
  c.rateHz = requiredPositive(p, "rate_hz");
  c.maxRangeM = requiredPositive(p, "max_range_m");
  requireKey(p, "min_range_m");
  c.minRangeM = p.getPositive("min_range_m", 0.0, true);
  if (c.minRangeM >= c.maxRangeM) throw InputError(path + ".min_range_m", "must be below max_range_m");
  readPattern(p, c);
  c.rangeNoiseStdM = p.getPositive("range_noise_std_m", 0.0, true);
  c.dropoutProbability = probability(p, "dropout_probability");
  readMountAndFaults(p, c);
  p.finish();
  return c;
}

void requireRateWithinSimulation(const RangeSensorConfig& config, double simulationDtS) {
  if (config.rateHz * simulationDtS > 1.0 + 1e-9) {
    std::ostringstream os;
    os << "must be at most the simulation rate " << 1.0 / simulationDtS << " Hz, got " << config.rateHz;
    throw InputError((config.sourcePath.empty() ? config.name : config.sourcePath) + ".rate_hz", os.str());
  }
}

}  // namespace morphplan
