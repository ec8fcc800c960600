#pragma once
// Registration of the built-in controllers. An explicit call (not a static initialiser), so a static
// link cannot drop them; pipeline/builtin_plugins.h calls it with the other families.
#include "plugins/api/registry.h"

namespace morphplan {

/** Adds every built-in controller to `registry`. */
void registerBuiltinControllers(PluginRegistry& registry);

}  // namespace morphplan
