#pragma once
// A pipeline YAML (configs/pipelines/*.yaml): which front-end, optimizer and controller to
// use, with their parameters, plus the limits and budgets shared by every stage.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/params.h"
#include "plugins/api/planning_problem.h"

namespace morphplan {

/** A component choice: registered type and its parameter block. */
struct ComponentConfig {
  std::string type;
  YAML::Node params;
};

/** What the plan pipeline does after a verification failure (the pipeline's `retry:` block). */
struct RetryPolicy {
  /** [max_retries] optimizer runs after the first one, 0..10 (while the total budget lasts). */
  int maxRetries = 2;
  /** [weight_factor] >= 1: retry k runs the optimizer with its constraint-penalty weights
   *  multiplied by weight_factor^k (TrajectoryOptimizer::withPenaltiesRaised). */
  double weightFactor = 10.0;
  /** [widen_margin_on_collision]: a retry after a collision also widens the safety margin by
   *  k x kCornerRoundingVoxels field voxels (collision/distance_field.h), which raised weights
   *  cannot do: the field rounds obstacle corners outwards. */
  bool widenMarginOnCollision = true;
  /** [pin_on_collision]: a retry after a collision also pins the trajectory to the front-end
   *  path at the contact (attempt_repair.h, TrajectoryOptimizer::withPins); the pins of every
   *  earlier collision are kept. */
  bool pinOnCollision = true;
  /** [refine_cap_rings] 0..8: when a collision's retry finds the front-end path itself in
   *  collision with the exact body (the sampled body model missed the obstacle, typically one
   *  poking into a flat face of the cylinder between the side rings), the front-end and the
   *  optimizer plan again with this many cap rings on each face (BodySampling::capRings;
   *  attempt_repair.h). Once per run; 0 turns the refinement off. */
  int refineCapRings = 2;

  /** Reads the `retry:` block (unknown keys are errors naming them). */
  static RetryPolicy fromParams(const Params& block);
};

/** A parsed pipeline. */
struct PipelineConfig {
  /** Path it was loaded from (for error messages). */
  std::string path;
  /** Pipeline name (file stem unless given). */
  std::string name;
  std::vector<std::string> pluginLibraries;
  RadiusMode radiusMode = RadiusMode::Adaptive;
  /** Radius in RadiusMode::Fixed, m. */
  double fixedRadius = 0.211;
  DynamicLimits limits;
  double safetyMargin = 0.05;
  BodySampling sampling;
  /** Whether the scene's payload is part of the collision model (post-grasp planning). */
  bool usePayload = false;
  /** Payload override (pipeline.payload), else the scene's, else the default box. */
  std::optional<Payload> payload;
  /** Budgets, s: front-end, optimizer, whole pipeline. */
  double frontendTimeBudgetS = 1.0;
  double optimizerTimeBudgetS = 1.0;
  double totalTimeBudgetS = 5.0;
  /** Distance field saturation, m. */
  double fieldMaxDistance = 2.0;
  /** How the distance field is computed (`field_method: separable | dynamic_edt3d`). */
  EdtMethod fieldMethod = EdtMethod::Separable;
  ComponentConfig frontend, optimizer, controller;
  /** The `retry:` block. */
  RetryPolicy retry;
};

/** Loads and validates a pipeline YAML (unknown keys are errors naming them). */
PipelineConfig loadPipeline(const std::string& path);

/** Loads every plugin library the pipeline names into the registry. */
class PluginRegistry;
void loadPipelinePlugins(const PipelineConfig& pipeline, PluginRegistry& registry);

}  // namespace morphplan
