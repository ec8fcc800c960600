#include "core/dynamic_obstacle.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace morphplan {

namespace {

// Folds one coordinate of an unbounded straight motion back into [lo, hi] (mirror images of
// the box tile the line, so the folded point is where the specular bounces put the centre).
// `directionSign` is +1 while the folded motion runs the way `velocity` points, -1 when
// reflected; at a face it is the sign just after the instant (the right-hand derivative).
double foldIntoInterval(double x, double velocity, double lo, double hi, double& directionSign) {
  const double span = hi - lo;
  directionSign = 1.0;
  if (!(span > 0.0)) return lo;
  double u = std::fmod(x - lo, 2.0 * span);
  if (u < 0.0) u += 2.0 * span;
  const bool forward = velocity >= 0.0 ? u < span : (u > 0.0 && u <= span);
  directionSign = forward ? 1.0 : -1.0;
  return u <= span ? lo + u : lo + 2.0 * span - u;
}

std::size_t waypointSegment(const ObstacleMotion& m, double t) {
  const auto it = std::upper_bound(m.times.begin(), m.times.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - m.times.begin());
  return std::min(std::max<std::size_t>(i, 1), m.times.size() - 1) - 1;
}

}  // namespace

Eigen::Vector3d DynamicObstacle::centreAt(double t) const {
  const ObstacleMotion& m = motion;
  switch (m.kind) {
    case ObstacleMotion::Kind::ConstantVelocity: return m.start + m.velocity * t;
    case ObstacleMotion::Kind::Waypoints: {
      if (m.points.size() == 1 || t <= m.times.front()) return m.points.front();
      if (t >= m.times.back()) return m.points.back();
      const std::size_t i = waypointSegment(m, t);
      const double s = (t - m.times[i]) / (m.times[i + 1] - m.times[i]);
      return m.points[i] + s * (m.points[i + 1] - m.points[i]);
    }
    case ObstacleMotion::Kind::Bounce: {
      Eigen::Vector3d c;
      for (int k = 0; k < 3; ++k) {
        double sign = 1.0;
        c[k] =
            foldIntoInterval(m.start[k] + m.velocity[k] * t, m.velocity[k], m.boxMin[k], m.boxMax[k], sign);
      }
      return c;
    }
  }
  return m.start;
}

Eigen::Vector3d DynamicObstacle::velocityAt(double t) const {
  const ObstacleMotion& m = motion;
  switch (m.kind) {
    case ObstacleMotion::Kind::ConstantVelocity: return m.velocity;
    case ObstacleMotion::Kind::Waypoints: {
      if (m.points.size() == 1 || t < m.times.front() || t >= m.times.back()) return Eigen::Vector3d::Zero();
      const std::size_t i = waypointSegment(m, t);
      return (m.points[i + 1] - m.points[i]) / (m.times[i + 1] - m.times[i]);
    }
    case ObstacleMotion::Kind::Bounce: {
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k) {
        double sign = 1.0;
        foldIntoInterval(m.start[k] + m.velocity[k] * t, m.velocity[k], m.boxMin[k], m.boxMax[k], sign);
        v[k] = m.boxMax[k] > m.boxMin[k] ? sign * m.velocity[k] : 0.0;
      }
      return v;
    }
  }
  return Eigen::Vector3d::Zero();
}

double DynamicObstacle::maxSpeed() const {
  const ObstacleMotion& m = motion;
  if (m.kind != ObstacleMotion::Kind::Waypoints) return m.velocity.norm();
  double best = 0.0;
  for (std::size_t i = 0; i + 1 < m.points.size(); ++i)
    best = std::max(best, (m.points[i + 1] - m.points[i]).norm() / (m.times[i + 1] - m.times[i]));
  return best;
}

double DynamicObstacle::boundingRadius() const {
  switch (shape) {
    case Shape::Box: return 0.5 * size.norm();
    case Shape::Cylinder: return std::hypot(radius, 0.5 * height);
    case Shape::Sphere: return radius;
  }
  return radius;
}

// The names are the scene YAML's keys (docs/SCENES.md), the only place obstacles come from.
void DynamicObstacle::validate(const std::string& where) const {
  switch (shape) {
    case Shape::Box:
      for (int k = 0; k < 3; ++k)
        if (!(size[k] > 0.0) || !std::isfinite(size[k]))
          throw InputError(where + ".size_m", "must be positive");
      break;
    case Shape::Cylinder:
      if (!(height > 0.0) || !std::isfinite(height))
        throw InputError(where + ".height_m", "must be positive");
      [[fallthrough]];
    case Shape::Sphere:
      if (!(radius > 0.0) || !std::isfinite(radius))
        throw InputError(where + ".radius_m", "must be positive");
      break;
  }
  const ObstacleMotion& m = motion;
  const std::string law = where + ".motion." +
                          (m.kind == ObstacleMotion::Kind::Bounce      ? "bounce"
                           : m.kind == ObstacleMotion::Kind::Waypoints ? "waypoints"
                                                                       : "constant_velocity");
  if (m.kind == ObstacleMotion::Kind::Waypoints) {
    if (m.points.empty()) throw InputError(law, "needs at least one waypoint");
    if (m.points.size() != m.times.size()) throw InputError(law, "needs one time per point");
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      const std::string at = law + "[" + std::to_string(i) + "]";
      if (!std::isfinite(m.times[i]) || !m.points[i].allFinite()) throw InputError(at, "must be finite");
      if (i > 0 && !(m.times[i] > m.times[i - 1]))
        throw InputError(at + ".t_s", "times must strictly increase");
    }
    return;
  }
  if (!m.start.allFinite()) throw InputError(law + ".start", "must be finite");
  if (!m.velocity.allFinite()) throw InputError(law + ".velocity_mps", "must be finite");
  if (m.kind == ObstacleMotion::Kind::Bounce) {
    if (!m.boxMin.allFinite() || !m.boxMax.allFinite()) throw InputError(law + ".box_min", "must be finite");
    for (int k = 0; k < 3; ++k)
      if (m.boxMax[k] < m.boxMin[k] || m.start[k] < m.boxMin[k] || m.start[k] > m.boxMax[k])
        throw InputError(law + ".box_min", "box_min .. box_max must contain the start and have min <= max");
  }
}

DynamicObstacle::Shape parseDynamicObstacleShape(const std::string& name, const std::string& where) {
  if (name == "box") return DynamicObstacle::Shape::Box;
  if (name == "cylinder") return DynamicObstacle::Shape::Cylinder;
  if (name == "sphere") return DynamicObstacle::Shape::Sphere;
  throw InputError(where, "unknown shape '" + name + "' (expected box, cylinder or sphere)");
}

}  // namespace morphplan
