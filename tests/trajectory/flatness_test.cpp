// Differential flatness: attitude, body rates and the attitude gradient against finite differences.
#include "core/flatness.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace morphplan {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return s;
}

TEST(Flatness, HoverIsIdentityAndYawRotatesAboutZ) {
  EXPECT_LT((attitudeFromAcceleration(Eigen::Vector3d::Zero(), 0.0) - Eigen::Matrix3d::Identity()).norm(),
            1e-15);
  const double yaw = 0.8;
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((attitudeFromAcceleration(Eigen::Vector3d::Zero(), yaw) - expected).norm(), 1e-15);
  EXPECT_LT(bodyRatesFromJerk(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), yaw).norm(), 1e-15);
  // Pure yaw rate at hover is a body z rate.
  EXPECT_NEAR(bodyRatesFromJerk(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), yaw, 0.5).z(), 0.5, 1e-15);
}

TEST(Flatness, ThrustAxisAlongAccelerationPlusGravity) {
  const Eigen::Vector3d a(3.0, -2.0, 1.0);
  const Eigen::Matrix3d r = attitudeFromAcceleration(a, 0.3);
  EXPECT_LT((r.col(2) - (a + Eigen::Vector3d(0, 0, kGravity)).normalized()).norm(), 1e-15);
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  // Heading: body y is normal to the heading [cos yaw, sin yaw, 0], body x in its plane with z_B.
  EXPECT_NEAR(r.col(1).dot(Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0)), 0.0, 1e-14);
  // Forward acceleration pitches the nose down (positive rotation about body y).
  EXPECT_GT(attitudeFromAcceleration(Eigen::Vector3d(2, 0, 0), 0.0)(0, 2), 0.0);
}

TEST(Flatness, DegenerateCasesStayFinite) {
  const Eigen::Matrix3d freeFall = attitudeFromAcceleration(Eigen::Vector3d(0, 0, -kGravity), 0.4);
  EXPECT_TRUE(freeFall.allFinite());
  EXPECT_NEAR(freeFall.determinant(), 1.0, 1e-12);
  const Eigen::Matrix3d sideways = attitudeFromAcceleration(Eigen::Vector3d(50, 0, -kGravity), 0.0);
  EXPECT_TRUE(sideways.allFinite());
  EXPECT_NEAR(sideways.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(
      bodyRatesFromJerk(Eigen::Vector3d(50, 0, -kGravity), Eigen::Vector3d(1, 2, 3), 0.0).allFinite());
  EXPECT_TRUE(attitudeGradientToAcceleration(Eigen::Vector3d(0, 0, -kGravity), 0.0, Eigen::Matrix3d::Ones())
                  .allFinite());
}

/** Body rates against the finite-difference derivative of R(a(t)) along a polynomial a(t). */
TEST(Flatness, BodyRatesMatchFiniteDifferencesOfTheAttitude) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d a0(u(rng), u(rng), u(rng)), a1(u(rng), u(rng), u(rng)), a2(u(rng), u(rng), u(rng));
    const double yaw0 = u(rng), yawRate = trial % 2 ? 0.0 : 0.25 * u(rng);
    auto acc = [&](double t) { return Eigen::Vector3d(a0 + a1 * t + a2 * t * t); };
    const double t = 0.3, h = 1e-6;
    const Eigen::Vector3d jerk = a1 + 2 * a2 * t;
    const Eigen::Matrix3d r = attitudeFromAcceleration(acc(t), yaw0 + yawRate * t);
    const Eigen::Matrix3d rDot = (attitudeFromAcceleration(acc(t + h), yaw0 + yawRate * (t + h)) -
                                  attitudeFromAcceleration(acc(t - h), yaw0 + yawRate * (t - h))) /
                                 (2 * h);
    const Eigen::Matrix3d omegaHat = r.transpose() * rDot;  // R' = R [w]x
    const Eigen::Vector3d fd(omegaHat(2, 1), omegaHat(0, 2), omegaHat(1, 0));
    const Eigen::Vector3d omega = bodyRatesFromJerk(acc(t), jerk, yaw0 + yawRate * t, yawRate);
    EXPECT_LT((omega - fd).norm(), 1e-6 * (1 + omega.norm()))
        << "trial " << trial << ": " << omega.transpose() << " vs " << fd.transpose();
    EXPECT_LT((omegaHat + omegaHat.transpose()).norm(), 1e-6);
    EXPECT_LT((skew(omega) - omegaHat).norm(), 1e-5);
  }
}

TEST(Flatness, AttitudeGradientMatchesCentralDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    const double yaw = u(rng);
    Eigen::Matrix3d g;
    for (int i = 0; i < 9; ++i) g(i / 3, i % 3) = u(rng);
    // L(R) = sum G_kl R_kl, so dL/dR = G.
    auto loss = [&](const Eigen::Vector3d& x) {
      return (g.array() * attitudeFromAcceleration(x, yaw).array()).sum();
    };
    const Eigen::Vector3d grad = attitudeGradientToAcceleration(a, yaw, g);
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[i] = h;
      const double fd = (loss(a + e) - loss(a - e)) / (2 * h);
      EXPECT_NEAR(grad[i], fd, 1e-6 * (1 + std::abs(fd))) << "trial " << trial << " component " << i;
    }
  }
}

}  // namespace
}  // namespace morphplan
