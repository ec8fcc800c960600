#include "plugins/controllers/register_controllers.h"

#include <memory>

#include "plugins/controllers/enhanced_controller.h"
#include "plugins/controllers/geometric_controller.h"
#include "plugins/controllers/nmpc_controller.h"

namespace morphplan {

void registerBuiltinControllers(PluginRegistry& registry) {
  registry.addController(
      "nmpc", [](const Params& p) { return std::make_unique<NmpcController>(readNmpcSettings(p)); },
      "Baseline NMPC (paper Eq. 14): 13-state model, inputs [F, tau], box-DDP real-time iteration at 100 Hz");
  registry.addController(
      "nmpc_enhanced",
      [](const Params& p) { return std::make_unique<EnhancedController>(readEnhancedSettings(p)); },
      "NMPC + external-force estimate/compensation + INDI torque, J(r) and H_k(r) updated (paper Sec. IV-C)");
  registry.addController(
      "geometric",
      [](const Params& p) { return std::make_unique<GeometricController>(readGeometricSettings(p)); },
      "Geometric SE(3) tracking controller (Lee, Leok, McClamroch 2010)");
}

}  // namespace morphplan
