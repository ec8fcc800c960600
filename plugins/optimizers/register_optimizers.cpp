#include "plugins/optimizers/register_optimizers.h"

#include "plugins/optimizers/shape_adaptive_optimizer.h"

namespace morphplan {

void registerBuiltinOptimizers(PluginRegistry& registry) {
  registry.addOptimizer(
      "minco_shape_adaptive",
      [](const Params& params) -> TrajectoryOptimizerPtr {
        return std::make_unique<ShapeAdaptiveOptimizer>(ShapeAdaptiveOptions::fromParams(params));
      },
      "MINCO in [p; r] (minimum jerk) with sampled dynamic, radius and full-shape safety penalties, L-BFGS");
}

}  // namespace morphplan
