#include "pipeline/builtin_plugins.h"

#include "plugins/controllers/register_controllers.h"
#include "plugins/frontends/register_frontends.h"
#include "plugins/optimizers/register_optimizers.h"

namespace morphplan {

PluginRegistry makeBuiltinRegistry() {
  PluginRegistry registry;
  registerBuiltinFrontEnds(registry);
  registerBuiltinOptimizers(registry);
  registerBuiltinControllers(registry);
  return registry;
}

}  // namespace morphplan
