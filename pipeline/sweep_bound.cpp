#include "pipeline/sweep_bound.h"

#include <array>
#include <cmath>
#include <limits>

#include "core/flatness.h"

namespace morphplan {
namespace {

// Below these the flatness frame changes branch (thrust direction or heading undefined): the
// rate bound would not hold, so such intervals get no bound. Far above flatness' own cut-offs.
constexpr double kMinThrust = 0.5;
constexpr double kMinHeading = 0.05;

}  // namespace

std::array<Eigen::Vector4d, 6> pieceDerivatives(const TrajectoryPiece& piece, double s) {
  std::array<Eigen::Vector4d, 6> d;
  const Eigen::Matrix<double, 6, 4>& c = piece.coefficients;
  for (int order = 0; order <= 5; ++order) {
    Eigen::Vector4d value = Eigen::Vector4d::Zero();
    for (int k = 5; k >= order; --k) {
      double factor = 1.0;
      for (int m = k - order + 1; m <= k; ++m) factor *= m;
      value = value * s + factor * c.row(k).transpose();
    }
    d[order] = value;
  }
  return d;
}

double sweptDistanceBound(const TrajectoryPiece& piece, double s0, double tau, double yaw,
                          const SweptBody& body) {
  return sweptDistanceBound(pieceDerivatives(piece, s0), tau, yaw, body);
}

double sweptDistanceBound(const std::array<Eigen::Vector4d, 6>& d, double tau, double yaw,
                          const SweptBody& body) {
  double pos[6], rad[6];
  for (int k = 0; k < 6; ++k) {
    pos[k] = d[k].head<3>().norm();
    rad[k] = std::abs(d[k](3));
  }
  // Taylor bound of the n-th derivative's change over tau, from the derivatives above it.
  auto change = [tau](const double* norms, int n) {
    double sum = 0.0, term = 1.0;
    for (int k = n + 1; k <= 5; ++k) {
      term *= tau / (k - n);
      sum += norms[k] * term;
    }
    return sum;
  };
  const double translation = change(pos, 0);
  const double radiusGrowth = change(rad, 0);

  const Eigen::Vector3d thrust0 = d[2].head<3>() + Eigen::Vector3d(0.0, 0.0, kGravity);
  const double thrustNorm0 = thrust0.norm();
  const double thrustChange = change(pos, 2);
  const double thrustMin = thrustNorm0 - thrustChange;
  if (!(thrustMin > kMinThrust)) return std::numeric_limits<double>::infinity();
  // |u/|u| - w/|w|| <= 2 |u - w| / |w|: how far the thrust axis can turn.
  const double axisChange = std::min(2.0, 2.0 * thrustChange / thrustNorm0);
  const Eigen::Vector3d z0 = thrust0 / thrustNorm0;
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const double cosHeading = std::abs(heading.dot(z0)) + axisChange;
  const double sinHeading = z0.cross(heading).norm() - axisChange;
  if (!(sinHeading > kMinHeading)) return std::numeric_limits<double>::infinity();
  const double jerkMax = pos[3] + change(pos, 3);
  const double tiltRate = jerkMax / thrustMin;
  const double rate = tiltRate * std::sqrt(1.0 + (cosHeading / sinHeading) * (cosHeading / sinHeading));
  const double attitude = std::min(2.0 * std::sqrt(2.0), std::sqrt(2.0) * rate * tau);

  const double radiusMax = std::abs(d[0](3)) + radiusGrowth;
  const double reach = std::max(std::hypot(radiusMax, body.halfHeight), body.payloadRadius);
  return translation + attitude * reach + radiusGrowth;
}

PieceTime pieceTimeAt(const PiecewiseTrajectory& trajectory, double t) {
  PieceTime at;
  trajectory.locate(t, at.piece, at.local);
  const std::vector<TrajectoryPiece>& pieces = trajectory.pieces();
  at.remaining = pieces[at.piece].duration - at.local;
  if (at.remaining < 1e-9 && at.piece + 1 < pieces.size()) {
    at.local -= pieces[at.piece].duration;
    ++at.piece;
    at.remaining = pieces[at.piece].duration - at.local;
  }
  return at;
}

}  // namespace morphplan
