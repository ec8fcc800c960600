#include "core/robot_model.h"

#include <console_bridge/console.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>

#include "core/errors.h"
#include "core/params.h"

namespace morphplan {

/** One link, flattened so the forward kinematics is a single pass (parents come first). */
struct RobotModel::LinkData {
  std::string name;
  /** Index of the parent link in links_, -1 for the root. */
  int parent = -1;
  /** Parent link frame -> joint frame at zero joint value. */
  Eigen::Isometry3d jointOrigin = Eigen::Isometry3d::Identity();
  /** Unit translation axis in the joint frame (prismatic joints; zero for fixed ones). */
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  /** Joint value = multiplier * q_morph + offset (the mimic relation; 1, 0 for morph itself). */
  double multiplier = 0.0, offset = 0.0;
  double mass = 0.0;
  /** Centre of mass and inertia about it, both in the link frame. */
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

namespace {

/** Collects urdfdom's console_bridge errors so they can go into the InputError message
 *  instead of stderr. console_bridge has one global handler, hence the mutex. */
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& parserMutex() {
  static std::mutex m;
  return m;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& path) {
  const std::string xml = readTextFile(path);
  CapturingHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  {
    std::lock_guard<std::mutex> lock(parserMutex());
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.errors.push_back(e.what());
    }
    console_bridge::useOutputHandler(previous);
  }
  // urdfdom skips a malformed element with an error and still returns a model: any error counts.
  if (!model || !handler.errors.empty()) {
    std::string what = "not a valid URDF";
    for (std::size_t i = 0; i < handler.errors.size() && i < 2; ++i)
      what += (i ? "; " : ": ") + handler.errors[i];
    throw InputError(path, what);
  }
  return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose, const std::string& where) {
  const double v[7] = {pose.position.x, pose.position.y, pose.position.z, pose.rotation.w,
                       pose.rotation.x, pose.rotation.y, pose.rotation.z};
  for (double x : v) requireFinite(x, where);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return t;
}

/** Inertia tensor about the link's centre of mass, link axes; rejects non-physical tensors. */
Eigen::Matrix3d linkInertia(const urdf::Inertial& in, const Eigen::Matrix3d& frame,
                            const std::string& where) {
  const double v[6] = {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
  for (double x : v) requireFinite(x, where + " inertia");
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  const double tol = 1e-9 * principal.cwiseAbs().maxCoeff();
  if (principal.minCoeff() <= 0.0) throw InputError(where + " inertia", "must be positive definite");
  if (principal[0] + principal[1] < principal[2] - tol)
    throw InputError(where + " inertia", "principal moments violate the triangle inequality");
  return frame * inertia * frame.transpose();
}

}  // namespace

namespace {

// The actuated joint 'morph': prismatic, not a mimic, with finite limits 0 < lower < upper
// (r_min, r_max).
void readMorphLimits(const urdf::ModelInterface& model, const std::string& urdfPath, double& rMin,
                     double& rMax) {
  const urdf::JointConstSharedPtr morph = model.getJoint("morph");
  if (!morph) throw InputError(urdfPath, "joint 'morph' is missing (the actuated prismatic joint)");
  if (morph->type != urdf::Joint::PRISMATIC) throw InputError(urdfPath, "joint 'morph' must be prismatic");
  if (morph->mimic) throw InputError(urdfPath, "joint 'morph' must not itself be a <mimic>");
  if (!morph->limits) throw InputError(urdfPath, "joint 'morph' has no <limit>");
  requireFinite(morph->limits->lower, urdfPath + ": joint 'morph' limit lower");
  requireFinite(morph->limits->upper, urdfPath + ": joint 'morph' limit upper");
  rMin = morph->limits->lower;
  rMax = morph->limits->upper;
  if (!(rMin > 0.0)) throw InputError(urdfPath, "joint 'morph' limit lower (r_min) must be > 0");
  if (!(rMin < rMax)) throw InputError(urdfPath, "joint 'morph' limits need lower (r_min) < upper (r_max)");
}

// The joint into a link: its origin, and for a prismatic joint (morph or a mimic of it) its
// axis and the mimic relation; counts the mimics.
void readParentJoint(const urdf::Joint& joint, const std::string& urdfPath, RobotModel::LinkData& data,
                     int& mimicCount) {
  const std::string jwhere = urdfPath + ": joint '" + joint.name + "'";
  data.jointOrigin = toIsometry(joint.parent_to_joint_origin_transform, jwhere + " origin");
  if (joint.type == urdf::Joint::PRISMATIC) {
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    for (int i = 0; i < 3; ++i) requireFinite(axis[i], jwhere + " axis");
    if (axis.norm() < 1e-9) throw InputError(jwhere, "axis must be non-zero");
    data.axis = axis.normalized();
    if (joint.name == "morph") {
      data.multiplier = 1.0;
    } else if (joint.mimic && joint.mimic->joint_name == "morph") {
      requireFinite(joint.mimic->multiplier, jwhere + " mimic multiplier");
      requireFinite(joint.mimic->offset, jwhere + " mimic offset");
      data.multiplier = joint.mimic->multiplier;
      data.offset = joint.mimic->offset;
      ++mimicCount;
    } else {
      throw InputError(jwhere, "prismatic joints must be 'morph' or <mimic joint=\"morph\">");
    }
  } else if (joint.type != urdf::Joint::FIXED) {
    throw InputError(jwhere, "only prismatic and fixed joints are supported");
  }
}

// The tree flattened depth-first from the root so parents precede children; `index` maps link
// names to positions. Exactly three joints must mimic 'morph'.
void flattenLinks(const urdf::ModelInterface& model, const std::string& urdfPath,
                  std::vector<std::shared_ptr<RobotModel::LinkData>>& links, std::vector<std::string>& names,
                  std::map<std::string, int>& index) {
  int mimicCount = 0;
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit = [&](const urdf::LinkConstSharedPtr& link,
                                                                        int parent) {
    const std::string where = urdfPath + ": link '" + link->name + "'";
    auto data = std::make_shared<RobotModel::LinkData>();
    data->name = link->name;
    data->parent = parent;
    if (const urdf::JointConstSharedPtr joint = link->parent_joint)
      readParentJoint(*joint, urdfPath, *data, mimicCount);
    if (!link->inertial) throw InputError(where, "has no <inertial>");
    const urdf::Inertial& in = *link->inertial;
    requireFinite(in.mass, where + " mass");
    if (!(in.mass > 0.0)) throw InputError(where, "mass must be > 0");
    const Eigen::Isometry3d frame = toIsometry(in.origin, where + " inertial origin");
    data->mass = in.mass;
    data->com = frame.translation();
    data->inertia = linkInertia(in, frame.linear(), where);

    const int self = static_cast<int>(links.size());
    index[link->name] = self;
    links.push_back(data);
    names.push_back(link->name);
    for (const urdf::LinkSharedPtr& child : link->child_links) visit(child, self);
  };
  if (!model.getRoot()) throw InputError(urdfPath, "no root link");
  visit(model.getRoot(), -1);
  if (mimicCount != 3)
    throw InputError(urdfPath,
                     "expected 3 joints with <mimic joint=\"morph\">, found " + std::to_string(mimicCount));
}

// The actuator figures of the YAML; every one must be in the file (a forgotten key must not
// fall back to a built-in value).
void readActuators(const Params& yaml, const std::string& yamlPath, ActuatorParams& a) {
  for (const char* key :
       {"thrust_coefficient_n_per_rpm2", "torque_coefficient_nm_per_rpm2", "motor_time_constant_s",
        "rotor_thrust_min_n", "rotor_thrust_max_n", "servo_time_constant_s", "servo_angle_at_min_radius_rad",
        "servo_angle_at_max_radius_rad", "rotors", "collision_height_m"})
    if (!yaml.has(key)) throw InputError(yamlPath + "." + key, "missing key");
  a.thrustCoefficient = yaml.getPositive("thrust_coefficient_n_per_rpm2", a.thrustCoefficient);
  a.torqueCoefficient = yaml.getPositive("torque_coefficient_nm_per_rpm2", a.torqueCoefficient);
  a.motorTimeConstant = yaml.getPositive("motor_time_constant_s", a.motorTimeConstant);
  a.minRotorThrust = yaml.getPositive("rotor_thrust_min_n", a.minRotorThrust, true);
  a.maxRotorThrust = yaml.getPositive("rotor_thrust_max_n", a.maxRotorThrust);
  if (!(a.minRotorThrust < a.maxRotorThrust))
    throw InputError(yamlPath + ".rotor_thrust_max_n", "must be greater than rotor_thrust_min_n");
  a.servoTimeConstant = yaml.getPositive("servo_time_constant_s", a.servoTimeConstant);
  a.servoAngleAtMinRadius = yaml.getDouble("servo_angle_at_min_radius_rad", a.servoAngleAtMinRadius);
  a.servoAngleAtMaxRadius = yaml.getDouble("servo_angle_at_max_radius_rad", a.servoAngleAtMaxRadius);
  if (a.servoAngleAtMinRadius == a.servoAngleAtMaxRadius)
    throw InputError(yamlPath + ".servo_angle_at_max_radius_rad",
                     "must differ from servo_angle_at_min_radius_rad");
  a.collisionHeight = yaml.getPositive("collision_height_m", a.collisionHeight);
}

// The four rotors of the YAML (`rotors`: {link, spin}), each a distinct link of the URDF.
void readRotors(const Params& yaml, const std::string& yamlPath, const std::string& urdfPath,
                std::map<std::string, int>& index, std::array<std::string, 4>& rotorLinks,
                std::array<int, 4>& rotorIndex, ActuatorParams& a) {
  const YAML::Node rotors = yaml.raw("rotors");
  if (!rotors || !rotors.IsSequence() || rotors.size() != 4)
    throw InputError(yamlPath + ".rotors", "expected a list of 4 {link, spin} entries");
  for (std::size_t j = 0; j < 4; ++j) {
    const Params rotor(rotors[j], yamlPath + ".rotors[" + std::to_string(j) + "]");
    const std::string link = rotor.getString("link", "");
    if (!index.count(link))
      throw InputError(rotor.context() + ".link", "no link '" + link + "' in " + urdfPath);
    for (std::size_t k = 0; k < j; ++k)
      if (rotorLinks[k] == link)
        throw InputError(rotor.context() + ".link", "rotor '" + link + "' listed twice");
    const int spin = rotor.getInt("spin", 0, -1, 1);
    if (spin == 0) throw InputError(rotor.context() + ".spin", "must be +1 or -1");
    rotor.finish();
    rotorLinks[j] = link;
    rotorIndex[j] = index[link];
    a.spinDirections[j] = spin;
  }
}

// The URDF collision cylinder, when present, must agree with the YAML height.
void checkCollisionHeight(const urdf::ModelInterface& model, const std::string& urdfPath,
                          const std::string& yamlPath, double collisionHeight) {
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (root->collision && root->collision->geometry &&
      root->collision->geometry->type == urdf::Geometry::CYLINDER) {
    const auto* cyl = static_cast<const urdf::Cylinder*>(root->collision->geometry.get());
    if (std::abs(cyl->length - collisionHeight) > 1e-9)
      throw InputError(
          yamlPath + ".collision_height_m",
          "disagrees with the collision cylinder length of link '" + root->name + "' in " + urdfPath);
  }
}

}  // namespace

std::shared_ptr<const RobotModel> RobotModel::load(const std::string& urdfPath, const std::string& yamlPath) {
  const urdf::ModelInterfaceSharedPtr urdfModel = parseUrdf(urdfPath);
  std::shared_ptr<RobotModel> robot(new RobotModel());
  readMorphLimits(*urdfModel, urdfPath, robot->rMin_, robot->rMax_);
  std::map<std::string, int> index;
  flattenLinks(*urdfModel, urdfPath, robot->links_, robot->linkNames_, index);
  const Params yaml(loadYamlFile(yamlPath), yamlPath);
  ActuatorParams& a = robot->actuators_;
  readActuators(yaml, yamlPath, a);
  readRotors(yaml, yamlPath, urdfPath, index, robot->rotorLinks_, robot->rotorIndex_, a);
  yaml.finish();
  checkCollisionHeight(*urdfModel, urdfPath, yamlPath, a.collisionHeight);

  // Thrust must point along body z, and the layout must be controllable over the whole range.
  for (double r : {robot->rMin_, robot->rMax_}) {
    std::vector<Eigen::Isometry3d> poses;
    robot->linkPoses(r, poses);
    for (std::size_t j = 0; j < 4; ++j) {
      const Eigen::Vector3d axis = poses[robot->rotorIndex_[j]].linear().col(2);
      if (axis.z() < 1.0 - 1e-9)
        throw InputError(urdfPath,
                         "rotor link '" + robot->rotorLinks_[j] + "' z axis must be the body z axis");
    }
    const Eigen::JacobiSVD<Eigen::Matrix4d> svd(robot->allocation(r));
    if (svd.singularValues()(3) < 1e-9 * svd.singularValues()(0))
      throw InputError(yamlPath + ".rotors", "rotor layout and spins give a singular allocation matrix");
  }
  return robot;
}

std::shared_ptr<const RobotModel> RobotModel::loadDefault() {
  static std::mutex mutex;
  static std::shared_ptr<const RobotModel> cached;
  std::lock_guard<std::mutex> lock(mutex);
  if (cached) return cached;

  // Source tree first (development), then the install tree relative to the running binary
  // (<prefix>/bin/morphplan -> <prefix>/share/morphplan/configs), then a configured prefix.
  std::vector<std::string> dirs;
#ifdef MORPHPLAN_SOURCE_DIR
  dirs.push_back(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/robots");
#endif
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0) {
    std::string path(exe, static_cast<std::size_t>(n));
    path = path.substr(0, path.find_last_of('/'));
    dirs.push_back(path + "/../share/morphplan/configs/robots");
  }
#ifdef MORPHPLAN_INSTALL_DATADIR
  dirs.push_back(std::string(MORPHPLAN_INSTALL_DATADIR) + "/robots");
#endif
  dirs.push_back("/usr/local/share/morphplan/configs/robots");
  for (const std::string& dir : dirs) {
    if (std::ifstream(dir + "/rr.urdf").good()) {
      cached = load(dir + "/rr.urdf", dir + "/rr.yaml");
      return cached;
    }
  }
  std::string tried;
  for (const std::string& dir : dirs) tried += (tried.empty() ? "" : ", ") + dir;
  throw InputError("rr.urdf", "shipped robot model not found (looked in " + tried + ")");
}

double RobotModel::clampRadius(double r) const {
  return std::min(std::max(r, rMin_), rMax_);
}

double RobotModel::checkedRadius(double r) const {
  requireFinite(r, "radius");
  return clampRadius(r);
}

void RobotModel::linkPoses(double r, std::vector<Eigen::Isometry3d>& poses) const {
  poses.resize(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const LinkData& link = *links_[i];
    Eigen::Isometry3d joint = link.jointOrigin;
    joint.translate((link.multiplier * r + link.offset) * link.axis);
    poses[i] = link.parent < 0 ? joint : poses[static_cast<std::size_t>(link.parent)] * joint;
  }
}

MassProperties RobotModel::massProperties(double r, const Payload* payload) const {
  const double q = checkedRadius(r);
  std::vector<Eigen::Isometry3d> poses;
  linkPoses(q, poses);
  // Each part as (mass, centre, inertia about its own centre in body axes).
  std::vector<std::tuple<double, Eigen::Vector3d, Eigen::Matrix3d>> parts;
  parts.reserve(links_.size() + 1);
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Eigen::Matrix3d& rot = poses[i].linear();
    parts.emplace_back(links_[i]->mass, poses[i] * links_[i]->com,
                       rot * links_[i]->inertia * rot.transpose());
  }
  if (payload) {
    payload->validate("payload");
    parts.emplace_back(payload->mass, payload->offset, payload->inertiaAboutCentre());
  }
  MassProperties out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& [m, c, inertia] : parts) {
    out.mass += m;
    moment += m * c;
  }
  out.com = moment / out.mass;
  out.inertia.setZero();
  for (const auto& [m, c, inertia] : parts) {
    const Eigen::Vector3d d = c - out.com;  // parallel-axis shift to the common centre
    out.inertia += inertia + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

std::array<Eigen::Vector3d, 4> RobotModel::rotorPositions(double r) const {
  std::vector<Eigen::Isometry3d> poses;
  linkPoses(checkedRadius(r), poses);
  std::array<Eigen::Vector3d, 4> out;
  for (std::size_t j = 0; j < 4; ++j) out[j] = poses[static_cast<std::size_t>(rotorIndex_[j])].translation();
  return out;
}

Eigen::Matrix4d RobotModel::allocation(double r, const Eigen::Vector3d& com) const {
  const std::array<Eigen::Vector3d, 4> l = rotorPositions(r);
  const double yawPerThrust = actuators_.torqueCoefficient / actuators_.thrustCoefficient;
  Eigen::Matrix4d h;
  for (std::size_t j = 0; j < 4; ++j) {
    const Eigen::Vector3d arm = l[j] - com;
    // tau = arm x (t e_z) = t [arm_y, -arm_x, 0]; a counter-clockwise rotor (+1) pushes the body clockwise.
    h.col(static_cast<Eigen::Index>(j)) << 1.0, arm.y(), -arm.x(),
        -actuators_.spinDirections[j] * yawPerThrust;
  }
  return h;
}

double RobotModel::servoAngle(double r) const {
  const double s = (checkedRadius(r) - rMin_) / (rMax_ - rMin_);
  return actuators_.servoAngleAtMinRadius +
         s * (actuators_.servoAngleAtMaxRadius - actuators_.servoAngleAtMinRadius);
}

double RobotModel::radiusFromServoAngle(double theta) const {
  requireFinite(theta, "servo angle");
  const double s = (theta - actuators_.servoAngleAtMinRadius) /
                   (actuators_.servoAngleAtMaxRadius - actuators_.servoAngleAtMinRadius);
  return clampRadius(rMin_ + s * (rMax_ - rMin_));
}

}  // namespace morphplan
