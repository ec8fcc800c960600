// Pipeline YAML loader, including the registry's parameter checks for every built-in type.
#include "core/errors.h"
#include "pipeline/pipeline_config.h"
#include "tests/fuzz/fuzz_support.h"

MORPHPLAN_FUZZ_ENTRY(pipeline_yaml) {
  const std::string path = morphplan::fuzz::writeScratch(data, size, ".yaml");
  try {
    morphplan::loadPipeline(path);
  } catch (const morphplan::InputError&) {
  }
  return 0;
}
