#include "core/yaw_profile.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace morphplan {

YawProfile::YawProfile(double yaw, double rate, double t0) {
  knots_.push_back({t0, yaw, rate, 0.0});
}

YawState YawProfile::at(double t) const {
  if (t <= knots_.front().t) return {knots_.front().yaw, knots_.front().rate, 0.0};
  if (t >= knots_.back().t) return {knots_.back().yaw, 0.0, 0.0};
  // Last knot at or before t (knots are few hundred at most; binary search keeps it cheap).
  const auto it =
      std::upper_bound(knots_.begin(), knots_.end(), t, [](double x, const Knot& k) { return x < k.t; });
  const Knot& k = *(it - 1);
  const double u = t - k.t;
  return {k.yaw + k.rate * u + 0.5 * k.acceleration * u * u, k.rate + k.acceleration * u, k.acceleration};
}

void YawProfile::append(double dt, double acceleration) {
  if (!(dt > 0.0) || !std::isfinite(acceleration)) throw InputError("yaw profile", "bad segment");
  Knot& last = knots_.back();
  last.acceleration = acceleration;
  Knot next;
  next.t = last.t + dt;
  next.yaw = last.yaw + last.rate * dt + 0.5 * acceleration * dt * dt;
  next.rate = last.rate + acceleration * dt;
  knots_.push_back(next);
}

void YawProfile::brakeToRest(double maxAcceleration) {
  const double rate = knots_.back().rate;
  if (rate != 0.0) append(std::abs(rate) / maxAcceleration, -std::copysign(maxAcceleration, rate));
  knots_.back().rate = 0.0;  // exactly (the division leaves a rounding residue)
}

double YawProfile::maxRate() const {
  double m = 0.0;
  for (const Knot& k : knots_) m = std::max(m, std::abs(k.rate));
  return m;
}

double YawProfile::maxAcceleration() const {
  double m = 0.0;
  for (std::size_t i = 0; i + 1 < knots_.size(); ++i) m = std::max(m, std::abs(knots_[i].acceleration));
  return m;
}

double wrapAngle(double angle) {
  angle = std::remainder(angle, 2.0 * M_PI);
  return angle <= -M_PI ? angle + 2.0 * M_PI : angle;
}

}  // namespace morphplan
