#include "app/view_obstacles.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace morphplan::app {
namespace {

using nlohmann::json;

/** Fixed sample step, s: between bends every motion law is linear, so this only guards a law
 *  added later that is not; the bends themselves are always sampled. */
constexpr double kStepS = 0.1;
/** Most samples per obstacle (a fast bounce in a small box has many bends). */
constexpr std::size_t kMaxSamples = 20000;

double rounded(double x, double scale) {
  return std::round(x * scale) / scale;
}

/** Times in (0, horizon) where the centre's velocity jumps. */
std::vector<double> bendTimes(const ObstacleMotion& m, double horizonS) {
  std::vector<double> out;
  if (m.kind == ObstacleMotion::Kind::Waypoints) {
    for (double t : m.times)
      if (t > 0.0 && t < horizonS) out.push_back(t);
  } else if (m.kind == ObstacleMotion::Kind::Bounce) {
    // Per axis, the unfolded coordinate start + v t crosses a face at lo + k (hi - lo).
    for (int k = 0; k < 3; ++k) {
      const double v = m.velocity[k], lo = m.boxMin[k], span = m.boxMax[k] - m.boxMin[k];
      if (v == 0.0 || !(span > 0.0)) continue;
      const double reach = m.start[k] + v * horizonS;
      const double first = std::ceil((std::min(m.start[k], reach) - lo) / span);
      const double last = std::floor((std::max(m.start[k], reach) - lo) / span);
      for (double j = first; j <= last && out.size() < kMaxSamples; j += 1.0) {
        const double t = (lo + j * span - m.start[k]) / v;
        if (t > 0.0 && t < horizonS) out.push_back(t);
      }
    }
  }
  return out;
}

const char* shapeName(DynamicObstacle::Shape s) {
  switch (s) {
    case DynamicObstacle::Shape::Box: return "box";
    case DynamicObstacle::Shape::Cylinder: return "cylinder";
    case DynamicObstacle::Shape::Sphere: return "sphere";
  }
  return "sphere";
}

json obstacleJson(const DynamicObstacle& o, double horizonS) {
  std::vector<double> times = bendTimes(o.motion, horizonS);
  for (double t = 0.0; t < horizonS; t += kStepS) times.push_back(t);
  times.push_back(horizonS);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return b - a < 1e-7; }),
              times.end());
  if (times.size() > kMaxSamples) {
    // Evenly thinned (the page then cuts corners at some bounces; it says how many samples).
    std::vector<double> thin;
    const double stride = static_cast<double>(times.size() - 1) / static_cast<double>(kMaxSamples - 1);
    for (std::size_t i = 0; i < kMaxSamples; ++i)
      thin.push_back(times[static_cast<std::size_t>(std::round(static_cast<double>(i) * stride))]);
    times = std::move(thin);
  }
  json t = json::array(), c = json::array();
  for (double ti : times) {
    t.push_back(rounded(ti, 1e6));
    // Sampled at the rounded time, so the page interpolates exactly the samples it was given.
    const Eigen::Vector3d p = o.centreAt(rounded(ti, 1e6));
    for (int k = 0; k < 3; ++k) c.push_back(rounded(p[k], 1e5));
  }
  json out = {{"name", o.name}, {"shape", shapeName(o.shape)}, {"t", t}, {"c", c}};
  if (o.shape == DynamicObstacle::Shape::Box)
    out["size"] = {o.size.x(), o.size.y(), o.size.z()};
  else
    out["radius"] = o.radius;
  if (o.shape == DynamicObstacle::Shape::Cylinder) out["height"] = o.height;
  return out;
}

double lastTime(const json& t) {
  return t.is_array() && !t.empty() && t.back().is_number() ? t.back().get<double>() : 0.0;
}

}  // namespace

json movingObstaclesJson(const Scene& scene, double horizonS) {
  json out = json::array();
  const double horizon = std::max(horizonS, kStepS);
  for (const DynamicObstacle& o : scene.dynamicObstacles) out.push_back(obstacleJson(o, horizon));
  return out;
}

double pageDurationS(const json& data, const Scene& scene) {
  double d = 0.0;
  for (const auto& plan : data.value("plans", json::array()))
    if (plan.contains("samples") && plan["samples"].is_object())
      d = std::max(d, lastTime(plan["samples"]["t"]));
  for (const auto& log : data.value("logs", json::array()))
    for (const auto& c : log.value("controllers", json::array())) d = std::max(d, lastTime(c["t"]));
  if (d > 0.0 || scene.dynamicObstacles.empty()) return d;
  d = 10.0;
  for (const DynamicObstacle& o : scene.dynamicObstacles)
    if (o.motion.kind == ObstacleMotion::Kind::Waypoints && !o.motion.times.empty())
      d = std::max(d, o.motion.times.back());
  return d;
}

}  // namespace morphplan::app
