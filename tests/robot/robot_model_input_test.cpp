// Every fault in the robot files is an InputError naming the file and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/robot_model.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/** Replaces the first (or every) occurrence of `from`; fails the test if there is none. */
std::string replace(std::string text, const std::string& from, const std::string& to, bool all = false) {
  std::size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "fixture text not found: " << from;
  while (pos != std::string::npos) {
    text.replace(pos, from.size(), to);
    pos = all ? text.find(from, pos + to.size()) : std::string::npos;
  }
  return text;
}

class RobotInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("morphplan_robot_input_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string src = std::string(MORPHPLAN_SOURCE_DIR) + "/configs/robots/";
    urdf = readFile(src + "rr.urdf");
    yaml = readFile(src + "rr.yaml");
    ASSERT_FALSE(urdf.empty());
    ASSERT_FALSE(yaml.empty());
  }
  void TearDown() override { fs::remove_all(dir); }

  /** Writes both files and expects load() to fail with a message containing every needle. */
  void expectError(const std::string& urdfText, const std::string& yamlText,
                   const std::vector<std::string>& needles) {
    const std::string u = (dir / "robot.urdf").string(), y = (dir / "robot.yaml").string();
    std::ofstream(u) << urdfText;
    std::ofstream(y) << yamlText;
    try {
      RobotModel::load(u, y);
      ADD_FAILURE() << "no InputError for a case expecting: " << needles.front();
    } catch (const InputError& e) {
      for (const std::string& n : needles) EXPECT_THAT(e.what(), HasSubstr(n));
    }
  }
  std::string urdfPath() const { return (dir / "robot.urdf").string(); }
  std::string yamlPath() const { return (dir / "robot.yaml").string(); }

  fs::path dir;
  std::string urdf, yaml;
};

TEST_F(RobotInputTest, UnmodifiedCopiesLoad) {
  std::ofstream(urdfPath()) << urdf;
  std::ofstream(yamlPath()) << yaml;
  EXPECT_NO_THROW(RobotModel::load(urdfPath(), yamlPath()));
}

TEST_F(RobotInputTest, MissingFiles) {
  std::ofstream(yamlPath()) << yaml;
  try {
    RobotModel::load((dir / "absent.urdf").string(), yamlPath());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir / "absent.urdf").string());
  }
  std::ofstream(urdfPath()) << urdf;
  try {
    RobotModel::load(urdfPath(), (dir / "absent.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir / "absent.yaml").string());
  }
}

TEST_F(RobotInputTest, NotXml) {
  expectError("<robot name=\"rr\"><link name=", yaml, {urdfPath(), "not a valid URDF"});
}

TEST_F(RobotInputTest, WithoutMorphJoint) {
  std::string u = replace(urdf, "name=\"morph\" type", "name=\"slide\" type");
  expectError(u, yaml, {urdfPath(), "'morph'"});
}

TEST_F(RobotInputTest, WithoutMimics) {
  const std::string u = replace(urdf, "<mimic joint=\"morph\" multiplier=\"1\" offset=\"0\"/>", "", true);
  expectError(u, yaml, {urdfPath(), "morph_2", "mimic"});
}

TEST_F(RobotInputTest, MimicOfAnotherJoint) {
  const std::string u = replace(urdf, "<mimic joint=\"morph\"", "<mimic joint=\"morph_2\"");
  expectError(u, yaml, {urdfPath(), "mimic"});
}

TEST_F(RobotInputTest, LowerLimitNotBelowUpper) {
  const std::string u = replace(urdf, "lower=\"0.131\" upper=\"0.211\"", "lower=\"0.211\" upper=\"0.211\"");
  expectError(u, yaml, {urdfPath(), "'morph' limits"});
}

TEST_F(RobotInputTest, MissingInertial) {
  const std::string block =
      "<inertial>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <mass value=\"0.050\"/>\n"
      "      <inertia ixx=\"6.2e-6\" ixy=\"0\" ixz=\"0\" iyy=\"6.2e-6\" iyz=\"0\" izz=\"4.9e-6\"/>\n"
      "    </inertial>";
  expectError(replace(urdf, block, ""), yaml, {urdfPath(), "rotor_1", "<inertial>"});
}

TEST_F(RobotInputTest, NaNMass) {
  expectError(replace(urdf, "<mass value=\"0.200\"/>", "<mass value=\"nan\"/>"), yaml,
              {urdfPath(), "mass", "arm_1"});
}

TEST_F(RobotInputTest, ZeroMassAndBadInertia) {
  expectError(replace(urdf, "<mass value=\"0.600\"/>", "<mass value=\"0\"/>"), yaml,
              {urdfPath(), "base_link", "mass"});
  expectError(replace(urdf, "izz=\"1.0e-3\"", "izz=\"5.0e-3\""), yaml, {urdfPath(), "base_link", "triangle"});
  expectError(replace(urdf, "izz=\"1.0e-3\"", "izz=\"-1.0e-3\""), yaml, {urdfPath(), "base_link", "inertia"});
}

TEST_F(RobotInputTest, NaNLimit) {
  expectError(replace(urdf, "upper=\"0.211\"", "upper=\"nan\""), yaml, {urdfPath(), "morph"});
}

TEST_F(RobotInputTest, UnsupportedJointType) {
  const std::string u = replace(urdf, "name=\"rotor_1_mount\" type=\"fixed\">",
                                "name=\"rotor_1_mount\" type=\"continuous\"><axis xyz=\"0 0 1\"/>");
  expectError(u, yaml, {urdfPath(), "rotor_1_mount"});
}

TEST_F(RobotInputTest, MalformedYaml) {
  expectError(urdf, "rotor_thrust_max_n: [8.0\nrotors: {", {yamlPath(), "malformed YAML"});
}

TEST_F(RobotInputTest, NaNYamlNumber) {
  expectError(urdf, replace(yaml, "rotor_thrust_max_n: 8.0", "rotor_thrust_max_n: .nan"),
              {yamlPath(), "rotor_thrust_max_n"});
}

TEST_F(RobotInputTest, YamlValuesValidated) {
  expectError(urdf, replace(yaml, "rotor_thrust_min_n: 0.15", "rotor_thrust_min_n: 9.0"),
              {yamlPath(), "rotor_thrust_max_n"});
  expectError(urdf, replace(yaml, "motor_time_constant_s: 0.03", "motor_time_constant_s: -0.03"),
              {yamlPath(), "motor_time_constant_s"});
  expectError(
      urdf,
      replace(yaml, "servo_angle_at_max_radius_rad: 3.14159265358979", "servo_angle_at_max_radius_rad: 0.0"),
      {yamlPath(), "servo_angle"});
  expectError(urdf, yaml + "max_thrust: 3\n", {yamlPath(), "max_thrust"});
  expectError(urdf, replace(yaml, "collision_height_m: 0.10", "collision_height_m: 0.12"),
              {yamlPath(), "collision_height_m"});
}

TEST_F(RobotInputTest, EveryYamlKeyIsRequired) {
  expectError(urdf, replace(yaml, "motor_time_constant_s: 0.03\n", ""),
              {yamlPath(), "motor_time_constant_s", "missing"});
  expectError(urdf, replace(yaml, "rotor_thrust_min_n: 0.15\n", ""),
              {yamlPath(), "rotor_thrust_min_n", "missing"});
  expectError(urdf, "collision_height_m: 0.1\n", {yamlPath(), "missing"});
  expectError(urdf, "- 1\n- 2\n", {yamlPath(), "mapping"});
}

TEST_F(RobotInputTest, RotorListValidated) {
  expectError(urdf, replace(yaml, "link: rotor_3,", "link: rotor_9,"),
              {yamlPath(), "rotors[2].link", "rotor_9"});
  expectError(urdf, replace(yaml, "link: rotor_3,", "link: rotor_1,"), {yamlPath(), "rotors[2].link"});
  expectError(urdf, replace(yaml, "{link: rotor_2, spin: -1}", "{link: rotor_2, spin: 0}"),
              {yamlPath(), "rotors[1].spin"});
  expectError(urdf, replace(yaml, "  - {link: rotor_4, spin: -1}   # 315 deg\n", ""), {yamlPath(), "rotors"});
  // All spins alike: no yaw authority, a singular allocation.
  expectError(urdf, replace(yaml, "spin: -1", "spin: 1", true), {yamlPath(), "singular"});
}

}  // namespace
}  // namespace morphplan
