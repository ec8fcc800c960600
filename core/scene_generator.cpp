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

std::vector<std::string> scenePresetNames() {
  return {"narrow_gaps", "grasp_transport", "pillars"};
}

Scene generateScene(const std::string& preset, std::uint64_t seed, const SceneGeneratorOptions& options) {
  if (!std::isfinite(options.rMin) || !std::isfinite(options.rMax) || options.rMin <= 0.0 ||
      options.rMax <= options.rMin)
    throw InputError("rMin/rMax", "need 0 < r_min < r_max");
  if (preset == "narrow_gaps") return detail::generateNarrowGaps(seed, options);
  if (preset == "grasp_transport") return detail::generateGraspTransport(seed, options);
  if (preset == "pillars") return detail::generatePillars(seed, options);
  std::string list;
  for (const auto& n : scenePresetNames()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("preset", "unknown preset '" + preset + "' (known: " + list + ")");
}

}  // namespace morphplan
