#include "pipeline/constant_velocity_filter.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace morphplan {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

Matrix6 transition(double dt) {
  Matrix6 F = Matrix6::Identity();
  F.topRightCorner<3, 3>() = dt * Eigen::Matrix3d::Identity();
  return F;
}

// Discretised white-noise acceleration (van Loan): exact for the constant-velocity model.
Matrix6 processNoise(double dt, double psd) {
  Matrix6 Q;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Q << dt * dt * dt / 3.0 * I, dt * dt / 2.0 * I, dt * dt / 2.0 * I, dt * I;
  return psd * Q;
}

}  // namespace

ConstantVelocityFilter::ConstantVelocityFilter(const Eigen::Vector3d& z, double timeS,
                                               const ConstantVelocityNoise& noise)
    : noise_(noise), time_(timeS) {
  x_ << z, Eigen::Vector3d::Zero();
  P_.setZero();
  P_.topLeftCorner<3, 3>().diagonal().setConstant(noise.measurementStdM * noise.measurementStdM);
  P_.bottomRightCorner<3, 3>().diagonal().setConstant(noise.initialVelocityStdMps *
                                                      noise.initialVelocityStdMps);
}

Matrix6 ConstantVelocityFilter::propagated(double dtS) const {
  const Matrix6 F = transition(dtS);
  return F * P_ * F.transpose() + processNoise(dtS, noise_.accelerationPsd);
}

void ConstantVelocityFilter::predictTo(double timeS) {
  const double dt = timeS - time_;
  if (!(dt > 0.0)) return;
  x_ = transition(dt) * x_;
  P_ = propagated(dt);
  time_ = timeS;
}

void ConstantVelocityFilter::mirror(int axis, double plane) {
  x_[axis] = 2.0 * plane - x_[axis];
  x_[3 + axis] = -x_[3 + axis];
  // x' = S x + const with S the sign flip of both entries: P' = S P S.
  Matrix6 S = Matrix6::Identity();
  S(axis, axis) = S(3 + axis, 3 + axis) = -1.0;
  P_ = S * P_ * S;
}

void ConstantVelocityFilter::update(const Eigen::Vector3d& z, double timeS) {
  predictTo(timeS);
  // H = [I 0]: the innovation covariance is the position block plus R.
  const Eigen::Matrix3d S = P_.topLeftCorner<3, 3>() +
                            noise_.measurementStdM * noise_.measurementStdM * Eigen::Matrix3d::Identity();
  const Eigen::Matrix<double, 6, 3> PHt = P_.leftCols<3>();
  const Eigen::Matrix<double, 6, 3> K = S.ldlt().solve(PHt.transpose()).transpose();
  x_ += K * (z - x_.head<3>());
  // Joseph form keeps P symmetric positive semi-definite under rounding.
  Matrix6 IKH = Matrix6::Identity();
  IKH.leftCols<3>() -= K;
  const double r2 = noise_.measurementStdM * noise_.measurementStdM;
  P_ = IKH * P_ * IKH.transpose() + r2 * K * K.transpose();
}

Eigen::Matrix3d ConstantVelocityFilter::positionCovarianceAfter(double dtS) const {
  return propagated(std::max(dtS, 0.0)).topLeftCorner<3, 3>();
}

double ConstantVelocityFilter::positionStdAfter(double dtS) const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(positionCovarianceAfter(dtS),
                                                           Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(eig.eigenvalues().maxCoeff(), 0.0));
}

}  // namespace morphplan
