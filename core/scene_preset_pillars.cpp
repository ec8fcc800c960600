// pillars: a random pillar field for comparing with Fast-Planner's kinodynamic A*
// (150 pillars of radius 0.2-0.4 m per 40 m, full height, 1 m clear of start and goal).
#include <cmath>

#include "core/errors.h"
#include "core/scene_generator.h"

namespace morphplan::detail {

Scene generatePillars(std::uint64_t seed, const SceneGeneratorOptions& o) {
  requireRange(o.length, 4.0, 2000.0, "length");
  requireRange(o.width, 4.0, 100.0, "width");
  requireRange(o.resolution, 0.02, 0.5, "resolution");
  if (o.pillarCount < -1 || o.pillarCount > 100000)
    throw InputError("pillarCount", "must be -1 or in [0, 100000]");
  constexpr double kHeight = 3.0, kFlight = 1.5, kKeepOut = 1.0;
  const double L = o.length, W = o.width;
  SceneRng rng(seed);
  Scene s;
  s.name = "pillars";
  s.resolution = o.resolution;
  s.bounds.min = Eigen::Vector3d::Zero();
  s.bounds.max = Eigen::Vector3d(L, W, kHeight);
  s.start = EndpointState{Eigen::Vector3d(1.0, W / 2, kFlight), o.rMax};
  s.goal = EndpointState{Eigen::Vector3d(L - 1.0, W / 2, kFlight), o.rMax};
  const int count = o.pillarCount >= 0 ? o.pillarCount : static_cast<int>(std::lround(150.0 * L / 40.0));
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const double radius = roundMm(rng.uniform(0.2, 0.4));
      const double x = roundMm(rng.uniform(0.0, L)), y = roundMm(rng.uniform(0.0, W));
      bool ok = true;
      for (const auto& e : {*s.start, *s.goal})
        ok = ok && std::hypot(x - e.position.x(), y - e.position.y()) >= radius + kKeepOut;
      if (!ok) continue;
      s.primitives.push_back(makeCylinder(x, y, kHeight / 2, radius, kHeight));
      break;
    }
  }
  finishScene(s);
  return s;
}

}  // namespace morphplan::detail
