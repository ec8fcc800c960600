#pragma once
// The registry with every built-in plugin registered (by explicit calls, so static linking
// cannot drop them).
#include "plugins/api/registry.h"

namespace morphplan {

/** A registry holding the built-in front-ends, optimizers and controllers. */
PluginRegistry makeBuiltinRegistry();

}  // namespace morphplan
