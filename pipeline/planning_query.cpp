#include "pipeline/planning_query.h"

#include "core/errors.h"

namespace morphplan {

PlanningProblem makePlanningProblem(ScenePtr scene, RobotModelPtr robot, const PipelineConfig& pipeline,
                                    const QueryOverrides& overrides) {
  PlanningProblem problem;
  problem.scene = scene;
  problem.robot = robot;
  const std::string where = scene->sourcePath.empty() ? std::string("scene") : scene->sourcePath;
  if (overrides.start) {
    problem.startPosition = *overrides.start;
  } else if (scene->start) {
    problem.startPosition = scene->start->position;
  } else {
    throw InputError("--start", "the scene " + where + " defines no start: give --start x,y,z");
  }
  if (overrides.goal) {
    problem.goalPosition = *overrides.goal;
  } else if (scene->goal) {
    problem.goalPosition = scene->goal->position;
  } else {
    throw InputError("--goal", "the scene " + where + " defines no goal: give --goal x,y,z");
  }
  if (!scene->bounds.contains(problem.startPosition))
    throw InputError(overrides.start ? "--start" : where + ": start", "lies outside the scene bounds");
  if (!scene->bounds.contains(problem.goalPosition))
    throw InputError(overrides.goal ? "--goal" : where + ": goal", "lies outside the scene bounds");

  problem.radiusMode = pipeline.radiusMode;
  problem.fixedRadius = pipeline.fixedRadius;
  if (pipeline.radiusMode == RadiusMode::Fixed &&
      (pipeline.fixedRadius < robot->minRadius() || pipeline.fixedRadius > robot->maxRadius()))
    throw InputError(pipeline.path + ": fixed_radius_m", "lies outside the robot's radius range");
  const double lo = problem.lowerRadius(), hi = problem.upperRadius();
  auto endpointRadius = [&](const std::optional<EndpointState>& e) {
    const double r = (e && e->radius && overrides.start == std::nullopt) ? *e->radius : hi;
    return std::min(hi, std::max(lo, r));
  };
  problem.startRadius = endpointRadius(scene->start);
  problem.goalRadius = endpointRadius(scene->goal);
  problem.limits = pipeline.limits;
  problem.safetyMargin = pipeline.safetyMargin;
  problem.sampling = pipeline.sampling;
  if (pipeline.usePayload)
    problem.payload = pipeline.payload ? pipeline.payload : scene->payload ? scene->payload : Payload{};
  problem.timeBudgetS = pipeline.frontendTimeBudgetS;
  problem.seed = overrides.seed.value_or(1);

  BodyShape shape;
  shape.height = robot->height();
  shape.payload = problem.payload;
  problem.collision = buildCollisionModels(*scene, shape, pipeline.sampling, pipeline.fieldMaxDistance,
                                           pipeline.fieldMethod, overrides.cacheDir);
  return problem;
}

}  // namespace morphplan
