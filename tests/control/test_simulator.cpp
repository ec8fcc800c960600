// The rigid-body simulator: equilibrium, conservation, allocation, servo, determinism, disturbances.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <fstream>

#include "core/errors.h"
#include "core/flatness.h"
#include "core/robot_model.h"
#include "sim/quadrotor_simulator.h"

using namespace morphplan;

namespace {

Eigen::Vector4d hoverThrusts(const RobotModel& robot, double r, const Payload* payload = nullptr) {
  const MassProperties mp = robot.massProperties(r, payload);
  Eigen::Vector4d w(mp.mass * kGravity, 0, 0, 0);
  return robot.allocation(r, mp.com).inverse() * w;
}

}  // namespace

TEST(Simulator, HoverEquilibriumHoldsAtEveryRadius) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  for (double r : {robot->minRadius(), 0.17, robot->maxRadius()}) {
    QuadrotorSimulator sim(robot, DisturbanceSettings{});
    VehicleState s;
    s.p = Eigen::Vector3d(1.0, -2.0, 1.5);
    const Eigen::Vector4d t = hoverThrusts(*robot, r);
    sim.reset(s, r, t);
    sim.setRadiusReference(r);
    sim.setRotorCommand(t);
    for (int i = 0; i < 3000; ++i) sim.step();
    EXPECT_NEAR(sim.time(), 3.0, 1e-9);
    EXPECT_LT((sim.state().p - s.p).norm(), 1e-8) << "r = " << r;
    EXPECT_LT(sim.state().v.norm(), 1e-8);
    EXPECT_LT(sim.state().omega.norm(), 1e-10);
    EXPECT_NEAR(sim.radius(), r, 1e-12);
  }
}

TEST(Simulator, FallsWithGravityWithoutThrust) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  DisturbanceSettings d;
  QuadrotorSimulator sim(robot, d);
  // Idle rotors still push min thrust each: acceleration (4 t_min / m - g).
  const double m = robot->massProperties(robot->maxRadius()).mass;
  sim.reset(VehicleState{}, robot->maxRadius(), Eigen::Vector4d::Zero());
  sim.setRotorCommand(Eigen::Vector4d::Zero());
  for (int i = 0; i < 1000; ++i) sim.step();
  const double a = 4.0 * robot->actuators().minRotorThrust / m - kGravity;
  EXPECT_NEAR(sim.state().v.z(), a * 1.0, 1e-6);
}

TEST(Simulator, TorqueFreeRotationConservesAngularMomentum) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const double r = 0.15;
  QuadrotorSimulator sim(robot, DisturbanceSettings{});
  VehicleState s;
  s.omega = Eigen::Vector3d(2.0, -1.0, 3.0);
  const Eigen::Vector4d t = Eigen::Vector4d::Constant(2.0);  // equal thrusts: zero torque
  sim.reset(s, r, t);
  sim.setRadiusReference(r);
  sim.setRotorCommand(t);
  const MassProperties mp = robot->massProperties(r);
  const auto momentum = [&] { return Eigen::Vector3d(sim.state().q * (mp.inertia * sim.state().omega)); };
  const auto energy = [&] { return 0.5 * sim.state().omega.dot(mp.inertia * sim.state().omega); };
  const Eigen::Vector3d L0 = momentum();
  const double E0 = energy();
  EXPECT_LT(sim.rotorWrench().tail<3>().norm(), 1e-12);
  for (int i = 0; i < 5000; ++i) sim.step();
  EXPECT_LT((momentum() - L0).norm(), 1e-7 * L0.norm());
  EXPECT_NEAR(energy(), E0, 1e-7 * E0);
  // Not trivially conserved: the body rates did change direction (J is not isotropic).
  EXPECT_GT((sim.state().omega - s.omega).norm(), 0.1);
}

TEST(Simulator, AllocationInvertibleAndRoundTripsOverRadiusRange) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const Eigen::Vector4d t(1.0, 2.5, 3.0, 4.2);
  for (int k = 0; k <= 16; ++k) {
    const double r = robot->minRadius() + (robot->maxRadius() - robot->minRadius()) * k / 16.0;
    const MassProperties mp = robot->massProperties(r);
    const Eigen::Matrix4d H = robot->allocation(r, mp.com);
    Eigen::FullPivLU<Eigen::Matrix4d> lu(H);
    ASSERT_TRUE(lu.isInvertible()) << "r = " << r;
    const Eigen::Vector4d back = H.inverse() * (H * t);
    EXPECT_LT((back - t).norm(), 1e-10) << "r = " << r;
    // The simulator's wrench from rotor states is H t.
    QuadrotorSimulator sim(robot, DisturbanceSettings{});
    sim.reset(VehicleState{}, r, t);
    EXPECT_LT((sim.rotorWrench() - H * t).norm(), 1e-12);
  }
  // The roll lever shrinks with the radius: torque per thrust difference is smaller at r_min.
  const Eigen::Matrix4d Hmin = robot->allocation(robot->minRadius()),
                        Hmax = robot->allocation(robot->maxRadius());
  EXPECT_LT(Hmin.row(1).cwiseAbs().sum(), Hmax.row(1).cwiseAbs().sum());
}

TEST(Simulator, ServoIsFirstOrderWithTimeConstantGamma) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  QuadrotorSimulator sim(robot, DisturbanceSettings{});
  sim.reset(VehicleState{}, robot->maxRadius(), hoverThrusts(*robot, robot->maxRadius()));
  sim.setRadiusReference(robot->minRadius());
  const double gamma = robot->actuators().servoTimeConstant;
  while (sim.time() < gamma - 1e-9) sim.step();
  const double frac = (sim.radius() - robot->minRadius()) / (robot->maxRadius() - robot->minRadius());
  EXPECT_NEAR(frac, std::exp(-1.0), 1e-4);
}

TEST(Simulator, SameSeedSameRunOtherSeedOtherGusts) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  DisturbanceSettings d;
  d.windEnabled = true;
  d.gustStd = 0.5;
  d.imuNoiseEnabled = true;
  d.gyroNoise = 0.01;
  auto run = [&](std::uint64_t seed) {
    QuadrotorSimulator sim(robot, d, 0.001, seed);
    const double r = robot->maxRadius();
    sim.reset(VehicleState{}, r, hoverThrusts(*robot, r));
    sim.setRotorCommand(hoverThrusts(*robot, r));
    for (int i = 0; i < 500; ++i) sim.step();
    return std::make_pair(sim.state().p, sim.measure().state.omega);
  };
  const auto a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_GT((a.first - c.first).norm(), 1e-6);
}

TEST(Simulator, PayloadGraspAndBladeOverlapChangeTheTruePlant) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  DisturbanceSettings d;
  d.payloadEnabled = true;
  d.graspTime = 0.5;
  d.overlapThrustLoss = 0.1;
  d.overlapOnsetRadius = 0.17;
  QuadrotorSimulator sim(robot, d);
  const double r = robot->minRadius();
  const Eigen::Vector4d t = hoverThrusts(*robot, r);
  sim.reset(VehicleState{}, r, t);
  const double m0 = sim.massProperties().mass;
  EXPECT_NEAR(sim.rotorWrench()(0), 0.9 * t.sum(), 1e-9);  // full 10 % loss at r_min
  sim.setRotorCommand(t);
  for (int i = 0; i < 600; ++i) sim.step();
  EXPECT_TRUE(sim.payloadAttached());
  EXPECT_NEAR(sim.massProperties().mass - m0, d.payload.mass, 1e-9);
  EXPECT_LT(sim.state().v.z(), -0.5);  // too little thrust now: it sinks
  EXPECT_EQ(sim.controllerPayload(), std::nullopt);
}

TEST(Disturbances, ShippedFilesLoadAndTyposAreErrors) {
  for (const char* name : {"none", "realistic", "grasp", "gust", "torque_step"}) {
    EXPECT_NO_THROW(
        loadDisturbances(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/" + name + ".yaml"))
        << name;
  }
  const DisturbanceSettings d =
      loadDisturbances(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/disturbances/realistic.yaml");
  EXPECT_TRUE(d.dragEnabled && d.windEnabled && d.torqueEnabled && d.imuNoiseEnabled);
  const std::string path = std::string(MORPHPLAN_BINARY_DIR) + "/bad_disturbances.yaml";
  std::ofstream(path) << "wind:\n  mean_forse_n: [1, 0, 0]\n";
  try {
    loadDisturbances(path);
    FAIL() << "typo accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mean_forse_n"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "drag:\n  linear_n_per_mps: -1\n";
  EXPECT_THROW(loadDisturbances(path), InputError);
  std::ofstream(path) << "morphing:\n  controller_model: psychic\n";
  EXPECT_THROW(loadDisturbances(path), InputError);
}
