#include "plugins/api/planning_problem.h"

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

CollisionModels buildCollisionModels(const Scene& scene, const BodyShape& shape, const BodySampling& sampling,
                                     double maxDistance, EdtMethod method) {
  CollisionModels models;
  models.field = DistanceField::fromScene(scene, maxDistance, method);
  models.clearance = std::make_shared<ShapeClearance>(models.field, shape, sampling);
  models.checker = std::make_shared<FclCollisionChecker>(scene, shape);
  return models;
}

}  // namespace morphplan
