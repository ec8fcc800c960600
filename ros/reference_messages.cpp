#include "ros/reference_messages.h"

#include <cmath>

#include "core/errors.h"

namespace morphplan::rosio {
namespace {

// Coefficients (lowest order first) of the quintic on [0, T] with value, slope and curvature
// (p, v, a) given at both ends.
Eigen::Matrix<double, 6, 1> hermite(double p0, double v0, double a0, double p1, double v1, double a1,
                                    double T) {
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  Eigen::Matrix<double, 6, 1> c;
  c << p0, v0, a0 / 2.0, (20.0 * (p1 - p0) - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3),
      (30.0 * (p0 - p1) + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T4),
      (12.0 * (p1 - p0) - 6.0 * (v1 + v0) * T - (a0 - a1) * T2) / (2.0 * T5);
  return c;
}

struct Knot {
  double t;
  Eigen::Vector4d p, v, a;
};

Knot knotAt(const trajectory_msgs::MultiDOFJointTrajectoryPoint& m,
            const trajectory_msgs::JointTrajectoryPoint& r, const std::string& where) {
  if (m.transforms.empty() || m.velocities.empty() || m.accelerations.empty())
    throw InputError(where, "trajectory point without transform, velocity or acceleration");
  if (r.positions.empty() || r.velocities.empty() || r.accelerations.empty())
    throw InputError(where, "radius point without position, velocity or acceleration");
  if (m.time_from_start != r.time_from_start) throw InputError(where, "trajectory and radius times differ");
  const auto& tr = m.transforms[0].translation;
  const auto& v = m.velocities[0].linear;
  const auto& a = m.accelerations[0].linear;
  Knot k;
  k.t = m.time_from_start.toSec();
  k.p << tr.x, tr.y, tr.z, r.positions[0];
  k.v << v.x, v.y, v.z, r.velocities[0];
  k.a << a.x, a.y, a.z, r.accelerations[0];
  if (!k.p.allFinite() || !k.v.allFinite() || !k.a.allFinite()) throw InputError(where, "non-finite point");
  return k;
}

}  // namespace

PiecewiseTrajectory referenceFromMessages(const trajectory_msgs::MultiDOFJointTrajectory& trajectory,
                                          const trajectory_msgs::JointTrajectory& radius,
                                          const std::string& where) {
  const std::size_t n = trajectory.points.size();
  if (n < 2) throw InputError(where, "trajectory has fewer than two points");
  if (radius.points.size() != n) throw InputError(where, "trajectory and radius differ in length");
  std::vector<TrajectoryPiece> pieces;
  pieces.reserve(n - 1);
  Knot k0 = knotAt(trajectory.points[0], radius.points[0], where);
  for (std::size_t i = 1; i < n; ++i) {
    const Knot k1 = knotAt(trajectory.points[i], radius.points[i], where);
    TrajectoryPiece piece;
    piece.duration = k1.t - k0.t;
    if (!(piece.duration > 0.0)) throw InputError(where, "times do not increase");
    for (int d = 0; d < 4; ++d)
      piece.coefficients.col(d) =
          hermite(k0.p(d), k0.v(d), k0.a(d), k1.p(d), k1.v(d), k1.a(d), piece.duration);
    pieces.push_back(piece);
    k0 = k1;
  }
  return PiecewiseTrajectory(std::move(pieces));
}

PiecewiseTrajectory hoverReference(const Eigen::Vector3d& position, double radius, double durationS) {
  TrajectoryPiece piece;
  piece.duration = durationS;
  piece.coefficients.row(0) << position.x(), position.y(), position.z(), radius;
  return PiecewiseTrajectory({piece});
}

}  // namespace morphplan::rosio
