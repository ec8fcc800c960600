// Preset dispatch and the generators' random numbers.
#include "core/scene_generator.h"

#include <cmath>

#include "core/errors.h"

namespace morphplan {
namespace detail {

SceneRng::SceneRng(std::uint64_t seed) : engine_(seed) {}

double SceneRng::unit() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double SceneRng::uniform(double lo, double hi) {
  return lo + (hi - lo) * unit();
}

std::uint64_t SceneRng::below(std::uint64_t n) {
  if (n <= 1) return 0;
  // Rejection keeps it unbiased and identical everywhere (no library distribution involved).
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return x % n;
}

double snapTo(double x, double step) {
  return std::round(x / step) * step;
}

}  // namespace detail

namespace {

// narrow_gaps and pillars with --moving-obstacles: crossers between start and goal, clear of
// the walls, on their own random stream (seed mixed with a constant).
void addMovers(Scene& s, std::uint64_t seed, const SceneGeneratorOptions& o) {
  detail::CrosserRegion region;
  region.xMin = s.start->position.x() + 2.0;
  region.xMax = s.goal->position.x() - 2.0;
  region.z = s.start->position.z();
  for (const Primitive& p : s.primitives)
    if (p.kind == Primitive::Kind::Wall) region.avoidX.push_back(p.centre.x());
  detail::addCorridorCrossers(s, o.movingObstacles, o.obstacleSpeedMps, region, seed ^ 0x6d6f76657273ULL,
                              "crosser_");
}

}  // namespace

std::vector<std::string> scenePresetNames() {
  return {"narrow_gaps", "grasp_transport", "pillars"};
}

std::vector<std::string> dynamicScenePresetNames() {
  return {"crossing"};
}

Scene generateScene(const std::string& preset, std::uint64_t seed, const SceneGeneratorOptions& options) {
  if (!std::isfinite(options.rMin) || !std::isfinite(options.rMax) || options.rMin <= 0.0 ||
      options.rMax <= options.rMin)
    throw InputError("rMin/rMax", "need 0 < r_min < r_max");
  detail::requireRange(options.obstacleSpeedMps, 0.0, 10.0, "obstacleSpeed");
  if (options.movingObstacles < -1 || options.movingObstacles > 100)
    throw InputError("movingObstacles", "must be -1 or in [0, 100]");
  if (preset == "crossing") return detail::generateCrossing(seed, options);
  if (preset == "grasp_transport") {
    if (options.movingObstacles > 0)
      throw InputError("movingObstacles", "grasp_transport has no moving obstacles");
    return detail::generateGraspTransport(seed, options);
  }
  if (preset == "narrow_gaps" || preset == "pillars") {
    Scene s = preset == "pillars" ? detail::generatePillars(seed, options)
                                  : detail::generateNarrowGaps(seed, options);
    if (options.movingObstacles > 0) addMovers(s, seed, options);
    return s;
  }
  std::string list;
  for (const auto& n : scenePresetNames()) list += (list.empty() ? "" : ", ") + n;
  for (const auto& n : dynamicScenePresetNames()) list += ", " + n;
  throw InputError("preset", "unknown preset '" + preset + "' (known: " + list + ")");
}

}  // namespace morphplan
