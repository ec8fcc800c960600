#pragma once
// Scenes and pipelines shared by the optimizer tests.
#include <memory>
#include <string>

#include "core/scene_generator.h"
#include "pipeline/pipeline_config.h"

namespace morphplan::test {

/** A 16 x 5 m narrow_gaps scene with two walls (seed 3), generated once per test process. */
inline ScenePtr smallNarrowGaps() {
  static ScenePtr scene = [] {
    SceneGeneratorOptions o;
    o.length = 16.0;
    o.width = 5.0;
    o.wallCount = 2;
    return std::make_shared<Scene>(generateScene("narrow_gaps", 3, o));
  }();
  return scene;
}

/** A shipped pipeline from configs/pipelines/, unmodified. */
inline PipelineConfig shippedPipeline(const std::string& name) {
  return loadPipeline(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/pipelines/" + name);
}

}  // namespace morphplan::test
