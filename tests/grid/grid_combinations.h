#pragma once
// The plan grid's axes, all read at run time: front-ends and optimizers from the built-in
// registry, scene presets from the generator, every radius mode; and the pipeline and planning
// problem of one combination (tests/grid/grid_settings.yaml).
#include <ostream>
#include <string>
#include <vector>

#include "pipeline/pipeline_config.h"
#include "plugins/api/planning_problem.h"
#include "plugins/api/registry.h"

namespace morphplan::test {

/** One cell of the grid. */
struct GridCombination {
  std::string frontend, optimizer, scene, mode;
  /** "frontend/optimizer/scene/mode": the key in reference_metrics.yaml. */
  std::string key() const;
  /** The gtest name: the key with "__" for "/". */
  std::string testName() const;
};

/** gtest prints the key. */
void PrintTo(const GridCombination& combination, std::ostream* os);

/** The built-in registry, made once. */
const PluginRegistry& gridRegistry();

/** Every combination of registered front-end, registered optimizer, scene preset and radius mode. */
std::vector<GridCombination> registeredCombinations();

/** The pipeline of a combination: grid_settings.yaml's `pipeline`, its scene's overrides, the mode,
 *  the front-end and optimizer with their `*_params` (or {}), loaded through loadPipeline. */
PipelineConfig gridPipeline(const GridCombination& combination);

/** The planning problem of a combination (the scene's start and goal, the settings' seed), built
 *  once per scene and mode and shared; the collision models are built once per scene. */
const PlanningProblem& gridProblem(const GridCombination& combination, const PipelineConfig& pipeline);

/** tests/grid/<name> in the source tree. */
std::string gridFile(const std::string& name);

}  // namespace morphplan::test
