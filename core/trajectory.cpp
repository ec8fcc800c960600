#include "core/trajectory.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.h"
#include "core/flatness.h"

namespace morphplan {

PiecewiseTrajectory::PiecewiseTrajectory(std::vector<TrajectoryPiece> pieces) : pieces_(std::move(pieces)) {
  startTimes_.reserve(pieces_.size());
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const std::string where = "trajectory.pieces[" + std::to_string(i) + "]";
    const double d = pieces_[i].duration;
    if (!std::isfinite(d) || d <= 0.0) throw InputError(where + ".duration", "must be a finite number > 0");
    if (!pieces_[i].coefficients.allFinite())
      throw InputError(where + ".coefficients", "must be finite numbers");
    startTimes_.push_back(totalDuration_);
    totalDuration_ += d;
  }
}

void PiecewiseTrajectory::locate(double t, std::size_t& piece, double& localTime) const {
  if (pieces_.empty()) throw std::logic_error("PiecewiseTrajectory::locate on an empty trajectory");
  if (std::isnan(t)) throw InputError("trajectory time", "is NaN");
  t = std::min(std::max(t, 0.0), totalDuration_);
  // A time on a boundary belongs to the later piece; T itself to the end of the last one.
  const auto it = std::upper_bound(startTimes_.begin(), startTimes_.end(), t);
  piece = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - startTimes_.begin() - 1, 0));
  localTime = std::min(std::max(t - startTimes_[piece], 0.0), pieces_[piece].duration);
}

Eigen::Vector4d PiecewiseTrajectory::evaluate(double t, int order) const {
  if (order < 0) throw std::invalid_argument("PiecewiseTrajectory::evaluate: negative derivative order");
  if (order > 5) return Eigen::Vector4d::Zero();
  std::size_t piece = 0;
  double s = 0.0;
  locate(t, piece, s);
  const Eigen::Matrix<double, 6, 4>& c = pieces_[piece].coefficients;
  // Horner on the order-th derivative: d^n/dt^n t^k = k!/(k-n)! t^(k-n).
  Eigen::Vector4d value = Eigen::Vector4d::Zero();
  for (int k = 5; k >= order; --k) {
    double factor = 1.0;
    for (int m = k - order + 1; m <= k; ++m) factor *= m;
    value = value * s + factor * c.row(k).transpose();
  }
  return value;
}

std::vector<FlatSample> sampleTrajectory(const PiecewiseTrajectory& trajectory, double dt, double yaw) {
  if (!std::isfinite(dt) || dt <= 0.0) throw InputError("sample dt", "must be a finite number > 0");
  requireFinite(yaw, "yaw");
  std::vector<FlatSample> out;
  if (trajectory.empty()) return out;
  const double total = trajectory.duration();
  // Samples at k dt strictly before T (with a little slack so T is not sampled twice), then T.
  const double count = std::ceil(total / dt - 1e-9);
  if (count > 1e7) throw InputError("sample dt", "gives more than 10^7 samples");
  const std::size_t n = static_cast<std::size_t>(std::max(count, 0.0));
  out.reserve(n + 1);
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (std::size_t k = 0; k <= n; ++k) {
    FlatSample s;
    s.t = k < n ? static_cast<double>(k) * dt : total;
    const Eigen::Vector4d pos = trajectory.evaluate(s.t, 0), vel = trajectory.evaluate(s.t, 1),
                          acc = trajectory.evaluate(s.t, 2), jerk = trajectory.evaluate(s.t, 3);
    s.p = pos.head<3>();
    s.v = vel.head<3>();
    s.a = acc.head<3>();
    s.jerk = jerk.head<3>();
    s.r = pos[3];
    s.rDot = vel[3];
    s.rDdot = acc[3];
    Eigen::Quaterniond q(attitudeFromAcceleration(s.a, yaw));
    // Keep consecutive quaternions in one hemisphere (w >= 0 for the first) so they interpolate.
    if ((k == 0 && q.w() < 0.0) || (k > 0 && q.coeffs().dot(previous.coeffs()) < 0.0)) q.coeffs() *= -1.0;
    previous = q;
    s.q = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
    s.omega = bodyRatesFromJerk(s.a, s.jerk, yaw, 0.0);
    out.push_back(s);
  }
  return out;
}

}  // namespace morphplan
