#include "plugins/api/planning_problem.h"

#include <chrono>

#include "core/errors.h"

namespace morphplan {

RadiusMode parseRadiusMode(const std::string& name, const std::string& where) {
  if (name == "adaptive") return RadiusMode::Adaptive;
  if (name == "max_size") return RadiusMode::MaxSize;
  if (name == "min_size") return RadiusMode::MinSize;
  if (name == "fixed") return RadiusMode::Fixed;
  throw InputError(where,
                   "unknown radius mode '" + name + "' (expected adaptive, max_size, min_size or fixed)");
}

const char* toString(RadiusMode mode) {
  switch (mode) {
    case RadiusMode::Adaptive: return "adaptive";
    case RadiusMode::MaxSize: return "max_size";
    case RadiusMode::MinSize: return "min_size";
    case RadiusMode::Fixed: return "fixed";
  }
  return "adaptive";
}

double PlanningProblem::lowerRadius() const {
  switch (radiusMode) {
    case RadiusMode::Adaptive: return robot->minRadius();
    case RadiusMode::MaxSize: return robot->maxRadius();
    case RadiusMode::MinSize: return robot->minRadius();
    case RadiusMode::Fixed: return fixedRadius;
  }
  return robot->minRadius();
}

double PlanningProblem::upperRadius() const {
  switch (radiusMode) {
    case RadiusMode::Adaptive: return robot->maxRadius();
    case RadiusMode::MaxSize: return robot->maxRadius();
    case RadiusMode::MinSize: return robot->minRadius();
    case RadiusMode::Fixed: return fixedRadius;
  }
  return robot->maxRadius();
}

bool PlanningProblem::holdsStartState() const {
  return stitchedStart || !startAcceleration.isZero(0.0) || !startJerk.isZero(0.0) || startRadiusRate != 0.0;
}

CollisionModels buildCollisionModels(const Scene& scene, const BodyShape& shape, const BodySampling& sampling,
                                     double maxDistance, EdtMethod method,
                                     const std::optional<std::string>& cacheDir) {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  DistanceFieldOptions options;
  options.maxDistance = maxDistance;
  options.method = method;
  if (cacheDir) options.cacheDir = *cacheDir;
  CollisionModels models;
  const auto t0 = Clock::now();
  models.field = DistanceField::fromScene(scene, options);
  const auto t1 = Clock::now();
  models.clearance = std::make_shared<ShapeClearance>(models.field, shape, sampling);
  const auto t2 = Clock::now();
  models.checker = std::make_shared<FclCollisionChecker>(scene, shape);
  const auto t3 = Clock::now();
  if (!scene.dynamicObstacles.empty())
    models.moving = std::make_shared<MovingObstacleSet>(scene.dynamicObstacles, shape);
  models.buildTimes.fieldS = seconds(t0, t1);
  models.buildTimes.fclTreeS = seconds(t2, t3);
  return models;
}

}  // namespace morphplan
