#include "plugins/controllers/thrust_allocation.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace morphplan {
namespace {

/** Largest s in [0, 1] with base + s * part inside [lo, hi] per rotor (base inside). */
double largestScale(const Eigen::Vector4d& base, const Eigen::Vector4d& part, double lo, double hi) {
  double s = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (part(i) > 0.0) s = std::min(s, (hi - base(i)) / part(i));
    if (part(i) < 0.0) s = std::min(s, (lo - base(i)) / part(i));
  }
  return std::max(s, 0.0);
}

bool inside(const Eigen::Vector4d& t, double lo, double hi) {
  return (t.array() >= lo).all() && (t.array() <= hi).all();
}

}  // namespace

Eigen::Vector4d allocateThrusts(const Eigen::Matrix4d& H, const Eigen::Vector4d& wrench, double lo,
                                double hi) {
  const Eigen::Matrix4d Hinv = H.inverse();
  Eigen::Vector4d t = Hinv * wrench;
  if (t.allFinite() && !inside(t, lo, hi)) {
    const Eigen::Vector4d thrustOnly = Hinv * Eigen::Vector4d(wrench(0), 0.0, 0.0, 0.0);
    const Eigen::Vector4d rollPitch = Hinv * Eigen::Vector4d(0.0, wrench(1), wrench(2), 0.0);
    const Eigen::Vector4d yaw = Hinv * Eigen::Vector4d(0.0, 0.0, 0.0, wrench(3));
    if (inside(thrustOnly + rollPitch, lo, hi)) {
      t = thrustOnly + rollPitch + largestScale(thrustOnly + rollPitch, yaw, lo, hi) * yaw;
    } else if (inside(thrustOnly, lo, hi)) {
      t = thrustOnly + largestScale(thrustOnly, rollPitch, lo, hi) * rollPitch;
    }
  }
  for (int i = 0; i < 4; ++i) t(i) = std::isfinite(t(i)) ? std::clamp(t(i), lo, hi) : lo;
  return t;
}

}  // namespace morphplan
