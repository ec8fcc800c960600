// RobotModel against hand computations for the shipped rr.urdf numbers.
#include "core/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/errors.h"

namespace morphplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The shipped URDF figures, written out independently of the loader.
constexpr double kBaseMass = 0.600, kArmMass = 0.200, kRotorMass = 0.050;
constexpr double kBaseComZ = -0.010, kArmInset = 0.020, kRotorInset = 0.045, kRotorZ = 0.020;
const Eigen::Vector3d kBaseI(6.25e-4, 6.25e-4, 1.0e-3);
const Eigen::Vector3d kArmI(5.55e-4, 4.1667e-5, 5.6667e-4);  // radial, tangential, vertical
const Eigen::Vector3d kRotorI(6.2e-6, 6.2e-6, 4.9e-6);

/** J(r) for the shipped model by hand: the four-fold symmetry cancels every product of
 *  inertia, a rotated arm box contributes (a + b) / 2 to xx and yy, and the parallel-axis terms
 *  use the distances to the overall centre of mass. */
Eigen::Matrix3d handInertia(double r, double* comZ) {
  const double mass = kBaseMass + 4 * kArmMass + 4 * kRotorMass;
  const double cz = (kBaseMass * kBaseComZ + 4 * kRotorMass * kRotorZ) / mass;
  const double ra = r - kArmInset, rr = r - kRotorInset;
  const double side = kBaseI.x() + kBaseMass * std::pow(kBaseComZ - cz, 2) + 2 * (kArmI.x() + kArmI.y()) +
                      4 * kArmMass * (ra * ra / 2 + cz * cz) + 4 * kRotorI.x() +
                      4 * kRotorMass * (rr * rr / 2 + std::pow(kRotorZ - cz, 2));
  const double vertical =
      kBaseI.z() + 4 * kArmI.z() + 4 * kArmMass * ra * ra + 4 * kRotorI.z() + 4 * kRotorMass * rr * rr;
  if (comZ) *comZ = cz;
  return Eigen::Vector3d(side, side, vertical).asDiagonal();
}

class RobotModelTest : public ::testing::Test {
 protected:
  RobotModelPtr robot = RobotModel::loadDefault();
};

TEST_F(RobotModelTest, LimitsAndActuatorsComeFromTheShippedFiles) {
  EXPECT_DOUBLE_EQ(robot->minRadius(), 0.131);
  EXPECT_DOUBLE_EQ(robot->maxRadius(), 0.211);
  EXPECT_DOUBLE_EQ(robot->height(), 0.10);
  EXPECT_DOUBLE_EQ(robot->actuators().thrustCoefficient, 7.19544e-9);
  EXPECT_DOUBLE_EQ(robot->actuators().torqueCoefficient, 1.07932e-10);
  EXPECT_EQ(robot->linkNames().size(), 9u);
  EXPECT_EQ(robot->linkNames().front(), "base_link");
  // Thrust-to-weight about 2.
  const double tw = 4 * robot->actuators().maxRotorThrust / (robot->massProperties(0.17).mass * 9.81);
  EXPECT_GT(tw, 1.8);
  EXPECT_LT(tw, 2.5);
}

TEST_F(RobotModelTest, MassEqualsSumOfLinkMassesAtEveryRadius) {
  for (double r : {0.131, 0.17, 0.211}) {
    EXPECT_NEAR(robot->massProperties(r).mass, kBaseMass + 4 * kArmMass + 4 * kRotorMass, 1e-12);
  }
}

TEST_F(RobotModelTest, InertiaMatchesHandComputationAtTheLimits) {
  for (double r : {robot->minRadius(), 0.5 * (robot->minRadius() + robot->maxRadius()), robot->maxRadius()}) {
    double cz = 0.0;
    const Eigen::Matrix3d expected = handInertia(r, &cz);
    const MassProperties mp = robot->massProperties(r);
    EXPECT_NEAR(mp.com.x(), 0.0, 1e-12);
    EXPECT_NEAR(mp.com.y(), 0.0, 1e-12);
    EXPECT_NEAR(mp.com.z(), cz, 1e-12);
    EXPECT_LT((mp.inertia - expected).cwiseAbs().maxCoeff(), 1e-12) << "r = " << r << "\n" << mp.inertia;
  }
  // Magnitudes for the record: J_zz 0.0146 at r_min, 0.0380 at r_max.
  EXPECT_NEAR(robot->massProperties(0.131).inertia(2, 2), handInertia(0.131, nullptr)(2, 2), 1e-15);
}

TEST_F(RobotModelTest, InertiaGrowsWithRadius) {
  Eigen::Vector3d previous = robot->massProperties(robot->minRadius()).inertia.diagonal();
  for (int i = 1; i <= 20; ++i) {
    const double r = robot->minRadius() + i * (robot->maxRadius() - robot->minRadius()) / 20;
    const Eigen::Vector3d d = robot->massProperties(r).inertia.diagonal();
    EXPECT_TRUE((d.array() > previous.array()).all()) << "r = " << r;
    previous = d;
  }
}

TEST_F(RobotModelTest, RotorPositionsLieOnTheDiagonalsInsideTheRing) {
  for (double r : {0.131, 0.2}) {
    const auto l = robot->rotorPositions(r);
    for (int j = 0; j < 4; ++j) {
      const double angle = kPi / 4 + j * kPi / 2;
      EXPECT_NEAR(l[j].x(), (r - kRotorInset) * std::cos(angle), 1e-12);
      EXPECT_NEAR(l[j].y(), (r - kRotorInset) * std::sin(angle), 1e-12);
      EXPECT_NEAR(l[j].z(), kRotorZ, 1e-12);
      EXPECT_LT(l[j].head<2>().norm(), r);
    }
  }
}

TEST_F(RobotModelTest, RadiusIsClampedAndNaNRejected) {
  EXPECT_DOUBLE_EQ(robot->clampRadius(0.05), 0.131);
  EXPECT_DOUBLE_EQ(robot->clampRadius(0.5), 0.211);
  EXPECT_NEAR(robot->rotorPositions(0.5)[0].head<2>().norm(), 0.211 - kRotorInset, 1e-12);
  EXPECT_THROW(robot->massProperties(std::nan("")), InputError);
}

TEST_F(RobotModelTest, AllocationIsWellConditionedAndRoundTrips) {
  const Eigen::Vector4d thrusts(1.1, 4.2, 3.3, 2.4);
  for (int i = 0; i <= 40; ++i) {
    const double r = robot->minRadius() + i * (robot->maxRadius() - robot->minRadius()) / 40;
    const Eigen::Vector3d com = robot->massProperties(r).com;
    const Eigen::Matrix4d h = robot->allocation(r, com);
    const Eigen::JacobiSVD<Eigen::Matrix4d> svd(h);
    const double cond = svd.singularValues()(0) / svd.singularValues()(3);
    EXPECT_LT(cond, 100.0) << "r = " << r;
    const Eigen::Vector4d wrench = h * thrusts;
    EXPECT_LT((h.inverse() * wrench - thrusts).norm(), 1e-10);
  }
}

TEST_F(RobotModelTest, AllocationTorquesFollowGeometryAndSpin) {
  const double r = 0.17;
  const Eigen::Matrix4d h = robot->allocation(r);
  const auto l = robot->rotorPositions(r);
  // Equal thrusts: total thrust, no torque.
  const Eigen::Vector4d hover = h * Eigen::Vector4d::Constant(2.0);
  EXPECT_NEAR(hover[0], 8.0, 1e-12);
  EXPECT_NEAR(hover.tail<3>().norm(), 0.0, 1e-12);
  // A single rotor: tau = l x F e_z, yaw reaction opposite to its spin.
  const double ratio = robot->actuators().torqueCoefficient / robot->actuators().thrustCoefficient;
  for (int j = 0; j < 4; ++j) {
    const Eigen::Vector3d tau = l[j].cross(Eigen::Vector3d::UnitZ());
    EXPECT_NEAR(h(1, j), tau.x(), 1e-12);
    EXPECT_NEAR(h(2, j), tau.y(), 1e-12);
    EXPECT_NEAR(h(3, j), -robot->actuators().spinDirections[j] * ratio, 1e-15);
  }
  // Torques are about the given centre of mass.
  const Eigen::Vector3d com(0.01, -0.02, 0.0);
  const Eigen::Matrix4d hc = robot->allocation(r, com);
  EXPECT_NEAR(hc(1, 0), l[0].y() - com.y(), 1e-12);
  EXPECT_NEAR(hc(2, 0), -(l[0].x() - com.x()), 1e-12);
}

TEST_F(RobotModelTest, PayloadComposesByTheParallelAxisTheorem) {
  const double r = 0.15;
  Payload p;  // 0.160 kg box 0.2 x 0.2 x 0.4 at z = -0.10
  const MassProperties bare = robot->massProperties(r);
  const MassProperties loaded = robot->massProperties(r, &p);
  EXPECT_NEAR(loaded.mass, bare.mass + 0.160, 1e-12);
  const Eigen::Vector3d com = (bare.mass * bare.com + p.mass * p.offset) / loaded.mass;
  EXPECT_LT((loaded.com - com).norm(), 1e-12);
  auto shift = [](double m, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d expected = bare.inertia + shift(bare.mass, bare.com - com) + p.inertiaAboutCentre() +
                                   shift(p.mass, p.offset - com);
  EXPECT_LT((loaded.inertia - expected).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_GT(loaded.inertia(0, 0), bare.inertia(0, 0));
  // An off-centre payload creates products of inertia.
  p.offset = Eigen::Vector3d(0.03, 0.02, -0.1);
  EXPECT_LT(robot->massProperties(r, &p).inertia(0, 1), -1e-6);
  // A bad payload is bad input.
  p.mass = -1.0;
  EXPECT_THROW(robot->massProperties(r, &p), InputError);
}

TEST_F(RobotModelTest, ServoAngleMapIsLinearAndInvertible) {
  const ActuatorParams& a = robot->actuators();
  EXPECT_DOUBLE_EQ(robot->servoAngle(robot->minRadius()), a.servoAngleAtMinRadius);
  EXPECT_DOUBLE_EQ(robot->servoAngle(robot->maxRadius()), a.servoAngleAtMaxRadius);
  EXPECT_NEAR(robot->servoAngle(0.171), 0.5 * (a.servoAngleAtMinRadius + a.servoAngleAtMaxRadius), 1e-12);
  for (double r : {0.131, 0.15, 0.2, 0.211})
    EXPECT_NEAR(robot->radiusFromServoAngle(robot->servoAngle(r)), r, 1e-12);
  EXPECT_DOUBLE_EQ(robot->radiusFromServoAngle(a.servoAngleAtMaxRadius + 10.0), robot->maxRadius());
}

TEST(Payload, InertiaOfBoxAndCylinder) {
  Payload box;
  box.size = Eigen::Vector3d(0.2, 0.3, 0.4);
  box.mass = 1.2;
  const Eigen::Matrix3d ib = box.inertiaAboutCentre();
  EXPECT_NEAR(ib(0, 0), 0.1 * (0.09 + 0.16), 1e-15);
  EXPECT_NEAR(ib(1, 1), 0.1 * (0.04 + 0.16), 1e-15);
  EXPECT_NEAR(ib(2, 2), 0.1 * (0.04 + 0.09), 1e-15);
  Payload cyl = box;
  cyl.shape = Payload::Shape::Cylinder;  // diameter 0.2, height 0.4
  const Eigen::Matrix3d ic = cyl.inertiaAboutCentre();
  EXPECT_NEAR(ic(0, 0), 1.2 * (3 * 0.01 + 0.16) / 12, 1e-15);
  EXPECT_NEAR(ic(2, 2), 0.5 * 1.2 * 0.01, 1e-15);
  EXPECT_EQ(ic(0, 1), 0.0);
}

TEST(Payload, ValidationNamesTheField) {
  Payload p;
  EXPECT_NO_THROW(p.validate("body"));
  p.size.y() = 0.0;
  try {
    p.validate("body");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "body.size");
  }
  p.shape = Payload::Shape::Cylinder;  // y unused by a cylinder
  EXPECT_NO_THROW(p.validate("body"));
  p.offset.x() = std::nan("");
  EXPECT_THROW(p.validate("body"), InputError);
  EXPECT_EQ(parsePayloadShape("cylinder", "s"), Payload::Shape::Cylinder);
  EXPECT_EQ(parsePayloadShape("box", "s"), Payload::Shape::Box);
  EXPECT_THROW(parsePayloadShape("sphere", "s"), InputError);
}

}  // namespace
}  // namespace morphplan
