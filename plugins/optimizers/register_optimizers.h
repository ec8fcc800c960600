#pragma once
// Registration of the built-in optimizers. An explicit call (not a static initialiser), so a static
// link cannot drop them; pipeline/builtin_plugins.h calls it with the other families.
#include "plugins/api/registry.h"

namespace morphplan {

/** Adds every built-in optimizer to `registry`. */
void registerBuiltinOptimizers(PluginRegistry& registry);

}  // namespace morphplan
