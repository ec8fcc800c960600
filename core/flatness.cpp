#include "core/flatness.h"

#include <cmath>

namespace morphplan {
namespace {

// Below these norms the thrust direction (free fall) or the heading (thrust axis along the
// heading) is undefined; the fallbacks keep the answers finite instead of NaN.
constexpr double kMinThrust = 1e-9;
constexpr double kMinHeading = 1e-9;

/** The frame construction shared by the attitude, its rates and its gradient:
 *  z_B = (a + g) / |a + g|, y_B = z_B x x_C / |z_B x x_C|, x_B = y_B x z_B. */
struct Frame {
  Eigen::Vector3d thrust;  // a + g e_z
  double thrustNorm = 0.0;
  Eigen::Vector3d x, y, z;
  Eigen::Vector3d xc, yc;    // heading [cos, sin, 0] and its left normal
  double headingNorm = 0.0;  // |z_B x x_C|; 0 when the fallback was used
};

Frame buildFrame(const Eigen::Vector3d& acceleration, double yaw) {
  Frame f;
  f.thrust = acceleration + Eigen::Vector3d(0.0, 0.0, kGravity);
  f.thrustNorm = f.thrust.norm();
  f.z = f.thrustNorm > kMinThrust ? Eigen::Vector3d(f.thrust / f.thrustNorm) : Eigen::Vector3d::UnitZ();
  f.xc = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  f.yc = Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
  const Eigen::Vector3d w = f.z.cross(f.xc);
  const double n = w.norm();
  if (n > kMinHeading) {
    f.headingNorm = n;
    f.y = w / n;
    f.x = f.y.cross(f.z);
  } else {
    // Thrust axis along the heading: take x_B from the left normal instead.
    f.x = f.yc.cross(f.z).normalized();
    f.y = f.z.cross(f.x);
  }
  return f;
}

}  // namespace

Eigen::Matrix3d attitudeFromAcceleration(const Eigen::Vector3d& acceleration, double yaw) {
  const Frame f = buildFrame(acceleration, yaw);
  Eigen::Matrix3d r;
  r.col(0) = f.x;
  r.col(1) = f.y;
  r.col(2) = f.z;
  return r;
}

Eigen::Vector3d bodyRatesFromJerk(const Eigen::Vector3d& acceleration, const Eigen::Vector3d& jerk,
                                  double yaw, double yawRate) {
  const Frame f = buildFrame(acceleration, yaw);
  if (f.thrustNorm <= kMinThrust) return Eigen::Vector3d::Zero();
  // dz_B/dt is the part of the jerk normal to the thrust, over the mass-normalised thrust;
  // dz_B/dt = w_y x_B - w_x y_B.
  const Eigen::Vector3d zDot = (jerk - f.z * f.z.dot(jerk)) / f.thrustNorm;
  const double wx = -f.y.dot(zDot);
  const double wy = f.x.dot(zDot);
  // w_z = y_B . dx_B/dt, differentiated through y_B = z_B x x_C / |z_B x x_C|.
  const double wz =
      f.headingNorm > 0.0 ? (wx * f.xc.dot(f.z) + yawRate * f.yc.dot(f.y)) / f.headingNorm : 0.0;
  return Eigen::Vector3d(wx, wy, wz);
}

Eigen::Vector3d attitudeGradientToAcceleration(const Eigen::Vector3d& acceleration, double yaw,
                                               const Eigen::Matrix3d& dLdR) {
  const Frame f = buildFrame(acceleration, yaw);
  if (f.thrustNorm <= kMinThrust) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d gx = dLdR.col(0), gy = dLdR.col(1), gz = dLdR.col(2);
  // Reverse mode through x = y x z, y = w / |w|, w = z x x_C, z = A / |A|.
  Eigen::Vector3d gzTotal = gz - f.y.cross(gx);  // x = y x z: dL/dz += -y x g_x
  if (f.headingNorm > 0.0) {
    const Eigen::Vector3d gyTotal = gy + f.z.cross(gx);  // dL/dy += z x g_x
    const Eigen::Vector3d gw = (gyTotal - f.y * f.y.dot(gyTotal)) / f.headingNorm;
    gzTotal += f.xc.cross(gw);  // w = -x_C x z
  }
  return (gzTotal - f.z * f.z.dot(gzTotal)) / f.thrustNorm;
}

}  // namespace morphplan
