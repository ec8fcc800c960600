// The constant-velocity Kalman filter (pipeline/constant_velocity_filter.*) against closed forms:
// without process noise and with a vague velocity prior it is the least-squares straight-line fit
// of the measurements; its predicted position covariance is F P F' + Q exactly.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <optional>
#include <random>

#include "pipeline/constant_velocity_filter.h"
#include "sim/random.h"

namespace morphplan {
namespace {

TEST(ConstantVelocityFilter, WithoutProcessNoiseItIsTheLeastSquaresLineFit) {
  ConstantVelocityNoise noise;
  noise.accelerationPsd = 0.0;
  noise.measurementStdM = 0.1;
  noise.initialVelocityStdMps = 1e4;  // vague: the fit is the data's alone
  std::mt19937_64 rng(7);
  const Eigen::Vector3d p0(1.0, -2.0, 0.5), v(0.7, 1.1, -0.2);
  const int n = 25;
  Eigen::MatrixXd A(n, 2);
  Eigen::MatrixXd b(n, 3);
  std::optional<ConstantVelocityFilter> filter;
  for (int k = 0; k < n; ++k) {
    const double t = 0.3 + 0.07 * k;
    const Eigen::Vector3d z =
        p0 + v * t +
        0.1 * Eigen::Vector3d(standardGaussian(rng), standardGaussian(rng), standardGaussian(rng));
    A.row(k) << 1.0, t;
    b.row(k) = z.transpose();
    if (!filter)
      filter.emplace(z, t, noise);
    else
      filter->update(z, t);
  }
  const Eigen::MatrixXd fit = A.colPivHouseholderQr().solve(b);  // rows: intercept, slope
  const double tn = 0.3 + 0.07 * (n - 1);
  const Eigen::Vector3d fitPosition = (fit.row(0) + tn * fit.row(1)).transpose();
  EXPECT_LT((filter->position() - fitPosition).norm(), 1e-5);
  EXPECT_LT((filter->velocity() - fit.row(1).transpose()).norm(), 1e-5);
  // The fit's slope variance sigma^2 / sum (t - mean)^2 is the filter's velocity variance.
  const double mean = A.col(1).mean();
  const double sxx = (A.col(1).array() - mean).square().sum();
  EXPECT_NEAR(filter->covariance()(3, 3), 0.01 / sxx, 1e-6);
}

TEST(ConstantVelocityFilter, PredictedCovarianceIsPropagatedExactly) {
  ConstantVelocityNoise noise;
  ConstantVelocityFilter f(Eigen::Vector3d::Zero(), 0.0, noise);
  f.update(Eigen::Vector3d(0.1, 0.0, 0.0), 0.1);
  const double dt = 0.8, q = noise.accelerationPsd;
  const Eigen::Matrix<double, 6, 6> P = f.covariance();
  Eigen::Matrix<double, 6, 6> F = Eigen::Matrix<double, 6, 6>::Identity();
  F.topRightCorner<3, 3>().diagonal().setConstant(dt);
  const Eigen::Matrix3d expected =
      (F * P * F.transpose()).topLeftCorner<3, 3>() + q * dt * dt * dt / 3.0 * Eigen::Matrix3d::Identity();
  EXPECT_LT((f.positionCovarianceAfter(dt) - expected).norm(), 1e-12);
  EXPECT_NEAR(f.positionStdAfter(dt), std::sqrt(expected(0, 0)), 1e-9);  // isotropic here
  EXPECT_GT(f.positionStdAfter(2.0 * dt), f.positionStdAfter(dt));
}

}  // namespace
}  // namespace morphplan
