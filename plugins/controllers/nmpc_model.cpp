#include "plugins/controllers/nmpc_model.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace morphplan {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

}  // namespace

void NmpcModel::update() {
  inertiaInverse_ = inertia.inverse();
}

NmpcState NmpcModel::derivative(const NmpcState& x, const NmpcInput& u) const {
  const double qw = x(6), qx = x(7), qy = x(8), qz = x(9);
  const Eigen::Vector3d w = x.segment<3>(10);
  const Eigen::Vector3d zB(2.0 * (qw * qy + qx * qz), 2.0 * (qy * qz - qw * qx),
                           qw * qw - qx * qx - qy * qy + qz * qz);
  NmpcState d;
  d.segment<3>(0) = x.segment<3>(3);
  d.segment<3>(3) = (u(0) * zB + externalForce) / mass;
  d(5) -= 9.81;
  d(6) = 0.5 * (-qx * w.x() - qy * w.y() - qz * w.z());
  d(7) = 0.5 * (qw * w.x() + qy * w.z() - qz * w.y());
  d(8) = 0.5 * (qw * w.y() - qx * w.z() + qz * w.x());
  d(9) = 0.5 * (qw * w.z() + qx * w.y() - qy * w.x());
  d.segment<3>(10) = inertiaInverse_ * (u.segment<3>(1) - w.cross(inertia * w));
  return d;
}

void NmpcModel::jacobians(const NmpcState& x, const NmpcInput& u, NmpcStateMatrix& A,
                          NmpcInputMatrix& B) const {
  const double qw = x(6), qx = x(7), qy = x(8), qz = x(9);
  const Eigen::Vector3d w = x.segment<3>(10);
  A.setZero();
  B.setZero();
  A.block<3, 3>(0, 3).setIdentity();
  const double s = 2.0 * u(0) / mass;
  // d z_B / d q, columns w, x, y, z.
  A.block<3, 1>(3, 6) = s * Eigen::Vector3d(qy, -qx, qw);
  A.block<3, 1>(3, 7) = s * Eigen::Vector3d(qz, -qw, -qx);
  A.block<3, 1>(3, 8) = s * Eigen::Vector3d(qw, qz, -qy);
  A.block<3, 1>(3, 9) = s * Eigen::Vector3d(qx, qy, qz);
  Eigen::Matrix4d Om;
  Om << 0, -w.x(), -w.y(), -w.z(), w.x(), 0, w.z(), -w.y(), w.y(), -w.z(), 0, w.x(), w.z(), w.y(), -w.x(), 0;
  A.block<4, 4>(6, 6) = 0.5 * Om;
  Eigen::Matrix<double, 4, 3> Xi;
  Xi << -qx, -qy, -qz, qw, -qz, qy, qz, qw, -qx, -qy, qx, qw;
  A.block<4, 3>(6, 10) = 0.5 * Xi;
  A.block<3, 3>(10, 10) = -inertiaInverse_ * (skew(w) * inertia - skew(inertia * w));
  B.block<3, 1>(3, 0) = Eigen::Vector3d(2.0 * (qw * qy + qx * qz), 2.0 * (qy * qz - qw * qx),
                                        qw * qw - qx * qx - qy * qy + qz * qz) /
                        mass;
  B.block<3, 3>(10, 1) = inertiaInverse_;
}

NmpcState NmpcModel::step(const NmpcState& x, const NmpcInput& u, double h) const {
  const NmpcState k1 = derivative(x, u);
  const NmpcState k2 = derivative(x + 0.5 * h * k1, u);
  const NmpcState k3 = derivative(x + 0.5 * h * k2, u);
  const NmpcState k4 = derivative(x + h * k3, u);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

NmpcState NmpcModel::stepWithJacobians(const NmpcState& x, const NmpcInput& u, double h, NmpcStateMatrix& Ad,
                                       NmpcInputMatrix& Bd) const {
  // Chain rule through the four stages: dk_j/dx = A_j (I + c_j h dk_{j-1}/dx).
  NmpcStateMatrix A;
  NmpcInputMatrix B;
  const NmpcStateMatrix I = NmpcStateMatrix::Identity();
  const NmpcState k1 = derivative(x, u);
  jacobians(x, u, A, B);
  const NmpcStateMatrix K1x = A;
  const NmpcInputMatrix K1u = B;
  const NmpcState x2 = x + 0.5 * h * k1;
  const NmpcState k2 = derivative(x2, u);
  jacobians(x2, u, A, B);
  const NmpcStateMatrix K2x = A * (I + 0.5 * h * K1x);
  const NmpcInputMatrix K2u = A * (0.5 * h * K1u) + B;
  const NmpcState x3 = x + 0.5 * h * k2;
  const NmpcState k3 = derivative(x3, u);
  jacobians(x3, u, A, B);
  const NmpcStateMatrix K3x = A * (I + 0.5 * h * K2x);
  const NmpcInputMatrix K3u = A * (0.5 * h * K2u) + B;
  const NmpcState x4 = x + h * k3;
  const NmpcState k4 = derivative(x4, u);
  jacobians(x4, u, A, B);
  const NmpcStateMatrix K4x = A * (I + h * K3x);
  const NmpcInputMatrix K4u = A * (h * K3u) + B;
  Ad = I + (h / 6.0) * (K1x + 2.0 * K2x + 2.0 * K3x + K4x);
  Bd = (h / 6.0) * (K1u + 2.0 * K2u + 2.0 * K3u + K4u);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace morphplan
