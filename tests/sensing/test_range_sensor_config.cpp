// The sensor YAML loader: the shipped files load with the figures of issue 16, and every bad
// value or unknown key is an InputError naming the file and the key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <string>

#include "core/errors.h"
#include "sim/range_sensor_config.h"
#include "tests/factory/files.h"

namespace morphplan {
namespace {

TEST(RangeSensorConfig, ShippedDepthCameraLoads) {
  const RangeSensorConfig c = loadRangeSensorConfig(test::sourcePath("configs/sensors/depth_camera.yaml"));
  EXPECT_EQ(c.name, "depth_camera");
  EXPECT_EQ(c.kind, RangeSensorConfig::Kind::DepthCamera);
  EXPECT_EQ(c.horizontalFovDeg, 87.0);
  EXPECT_EQ(c.verticalFovDeg, 58.0);
  EXPECT_EQ(c.rateHz, 15.0);
  EXPECT_EQ(c.minRangeM, 0.3);
  EXPECT_EQ(c.maxRangeM, 6.0);
  EXPECT_GE(c.columns, 1);
  EXPECT_GE(c.rows, 1);
  EXPECT_FALSE(c.blindFromS.has_value());
}

TEST(RangeSensorConfig, ShippedLidarLoads) {
  const RangeSensorConfig c = loadRangeSensorConfig(test::sourcePath("configs/sensors/lidar_16.yaml"));
  EXPECT_EQ(c.name, "lidar_16");
  EXPECT_EQ(c.kind, RangeSensorConfig::Kind::Lidar);
  EXPECT_EQ(c.rows, 16);
  EXPECT_EQ(c.verticalFovDeg, 30.0);
  EXPECT_EQ(c.horizontalFovDeg, 360.0);
  EXPECT_EQ(c.rateHz, 10.0);
  EXPECT_EQ(c.minRangeM, 0.5);
  EXPECT_EQ(c.maxRangeM, 10.0);
}

// A valid camera file with every key, and one with a fault written over it.
YAML::Node validCamera() {
  YAML::Node n;
  n["kind"] = "depth_camera";
  n["rate_hz"] = 15;
  n["min_range_m"] = 0.3;
  n["max_range_m"] = 6.0;
  n["horizontal_fov_deg"] = 87;
  n["vertical_fov_deg"] = 58;
  n["columns"] = 16;
  n["rows"] = 12;
  n["range_noise_std_m"] = 0.01;
  n["dropout_probability"] = 0.05;
  n["mount"]["offset_m"] = std::vector<double>{0.0, 0.0, 0.05};
  n["mount"]["pitch_deg"] = 10;
  n["faults"]["blind_from_s"] = 3.0;
  return n;
}

YAML::Node validLidar() {
  YAML::Node n = validCamera();
  n["kind"] = "lidar";
  n.remove("rows");
  n["beams"] = 16;
  n["horizontal_fov_deg"] = 360;
  n["vertical_fov_deg"] = 30;
  return n;
}

std::string writeYaml(const YAML::Node& node, const std::string& name) {
  const std::string path = test::scratchDir("sensing_config_" + name) + "/" + name + ".yaml";
  std::ofstream(path) << node;
  return path;
}

// Loads `node` as a file and returns the InputError's message after the file name (empty if it
// loaded), so a key is not found in the scratch file's own name.
std::string loadError(const YAML::Node& node, const std::string& name) {
  const std::string path = writeYaml(node, name);
  try {
    loadRangeSensorConfig(path);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << "the message starts with the file: " << e.what();
    return std::string(e.what()).substr(path.size());
  }
  return "";
}

TEST(RangeSensorConfig, ValidFilesRoundTripEveryKey) {
  const RangeSensorConfig c = loadRangeSensorConfig(writeYaml(validCamera(), "valid_camera"));
  EXPECT_EQ(c.columns, 16);
  EXPECT_EQ(c.rows, 12);
  EXPECT_EQ(c.rangeNoiseStdM, 0.01);
  EXPECT_EQ(c.dropoutProbability, 0.05);
  EXPECT_EQ(c.mountOffset, Eigen::Vector3d(0.0, 0.0, 0.05));
  EXPECT_EQ(c.mountPitchDeg, 10.0);
  ASSERT_TRUE(c.blindFromS.has_value());
  EXPECT_EQ(*c.blindFromS, 3.0);
  const RangeSensorConfig l = loadRangeSensorConfig(writeYaml(validLidar(), "valid_lidar"));
  EXPECT_EQ(l.kind, RangeSensorConfig::Kind::Lidar);
  EXPECT_EQ(l.rows, 16);
}

struct BadCase {
  std::string name;      // scratch file name
  std::string expected;  // the key the message must name
  std::function<void(YAML::Node&)> spoil;
  bool lidar = false;
};

TEST(RangeSensorConfig, EveryBadValueNamesItsKey) {
  const std::vector<BadCase> cases = {
      {"unknown_top", "colums", [](YAML::Node& n) { n["colums"] = 3; }},
      {"unknown_mount", "yaw_deg", [](YAML::Node& n) { n["mount"]["yaw_deg"] = 3; }},
      {"unknown_fault", "deaf_from_s", [](YAML::Node& n) { n["faults"]["deaf_from_s"] = 3; }},
      {"rows_on_lidar", "rows", [](YAML::Node& n) { n["rows"] = 4; }, true},
      {"kind", ".kind", [](YAML::Node& n) { n["kind"] = "sonar"; }},
      {"no_kind", ".kind", [](YAML::Node& n) { n.remove("kind"); }},
      {"range_zero", ".max_range_m", [](YAML::Node& n) { n["max_range_m"] = 0; }},
      {"range_negative", ".max_range_m", [](YAML::Node& n) { n["max_range_m"] = -2; }},
      {"range_text", ".max_range_m", [](YAML::Node& n) { n["max_range_m"] = "far"; }},
      {"min_negative", ".min_range_m", [](YAML::Node& n) { n["min_range_m"] = -0.1; }},
      {"min_above_max", ".min_range_m", [](YAML::Node& n) { n["min_range_m"] = 6.0; }},
      {"hfov_zero", ".horizontal_fov_deg", [](YAML::Node& n) { n["horizontal_fov_deg"] = 0; }},
      {"hfov_pinhole", ".horizontal_fov_deg", [](YAML::Node& n) { n["horizontal_fov_deg"] = 180; }},
      {"hfov_lidar", ".horizontal_fov_deg", [](YAML::Node& n) { n["horizontal_fov_deg"] = 361; }, true},
      {"vfov_negative", ".vertical_fov_deg", [](YAML::Node& n) { n["vertical_fov_deg"] = -5; }},
      {"vfov_lidar", ".vertical_fov_deg", [](YAML::Node& n) { n["vertical_fov_deg"] = 200; }, true},
      {"columns_zero", ".columns", [](YAML::Node& n) { n["columns"] = 0; }},
      {"columns_fraction", ".columns", [](YAML::Node& n) { n["columns"] = 2.5; }},
      {"rows_zero", ".rows", [](YAML::Node& n) { n["rows"] = 0; }},
      {"beams_zero", ".beams", [](YAML::Node& n) { n["beams"] = 0; }, true},
      {"no_beams", ".beams", [](YAML::Node& n) { n.remove("beams"); }, true},
      {"dropout_above", ".dropout_probability", [](YAML::Node& n) { n["dropout_probability"] = 1.5; }},
      {"dropout_below", ".dropout_probability", [](YAML::Node& n) { n["dropout_probability"] = -0.1; }},
      {"noise_negative", ".range_noise_std_m", [](YAML::Node& n) { n["range_noise_std_m"] = -0.01; }},
      {"rate_zero", ".rate_hz", [](YAML::Node& n) { n["rate_hz"] = 0; }},
      {"rate_negative", ".rate_hz", [](YAML::Node& n) { n["rate_hz"] = -15; }},
      {"no_rate", ".rate_hz", [](YAML::Node& n) { n.remove("rate_hz"); }},
      {"pitch", ".pitch_deg", [](YAML::Node& n) { n["mount"]["pitch_deg"] = 120; }},
      {"offset", ".offset_m", [](YAML::Node& n) { n["mount"]["offset_m"] = 0.1; }},
      {"blind_negative", ".blind_from_s", [](YAML::Node& n) { n["faults"]["blind_from_s"] = -1; }},
  };
  for (const BadCase& c : cases) {
    YAML::Node n = c.lidar ? validLidar() : validCamera();
    c.spoil(n);
    const std::string message = loadError(n, c.name);
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": '" << message << "'";
  }
}

TEST(RangeSensorConfig, NotAMappingAndMissingFileAreInputErrors) {
  EXPECT_NE(loadError(YAML::Node(std::vector<int>{1, 2}), "sequence").find("mapping"), std::string::npos);
  EXPECT_THROW(loadRangeSensorConfig(test::scratchDir("sensing_missing") + "/none.yaml"), InputError);
}

TEST(RangeSensorConfig, ARateAboveTheSimulationRateNamesRateHz) {
  RangeSensorConfig c = loadRangeSensorConfig(writeYaml(validCamera(), "rate_check"));
  EXPECT_NO_THROW(requireRateWithinSimulation(c, 0.001));
  c.rateHz = 1000.0;
  EXPECT_NO_THROW(requireRateWithinSimulation(c, 0.001));  // one scan per step is the limit
  c.rateHz = 2000.0;
  try {
    requireRateWithinSimulation(c, 0.001);
    ADD_FAILURE() << "a 2 kHz sensor on a 1 kHz simulation was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), c.sourcePath + ".rate_hz");
  }
}

}  // namespace
}  // namespace morphplan
