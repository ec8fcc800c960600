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
  /** How the distance field is computed (`field_method: dynamic_edt3d | separable`). */
  EdtMethod fieldMethod = EdtMethod::DynamicEdt3d;
  ComponentConfig frontend, optimizer, controller;
};

/** Loads and validates a pipeline YAML (unknown keys are errors naming them). */
PipelineConfig loadPipeline(const std::string& path);

/** Loads every plugin library the pipeline names into the registry. */
class PluginRegistry;
void loadPipelinePlugins(const PipelineConfig& pipeline, PluginRegistry& registry);

}  // namespace morphplan
