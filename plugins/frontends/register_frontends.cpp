#include "plugins/frontends/register_frontends.h"

#include <memory>
#include <string>

#include "plugins/frontends/kinodynamic_astar.h"
#include "plugins/frontends/ompl_geometric_frontend.h"
#include "plugins/frontends/ompl_sst_frontend.h"

namespace morphplan {

namespace {

struct GeometricEntry {
  const char* type;
  const char* planner;
  const char* description;
};

// One registered type per OMPL planner, so every one of them is covered by the shared
// front-end tests.
const GeometricEntry kGeometric[] = {
    {"ompl_rrtconnect", "RRTConnect",
     "OMPL RRT-Connect on R^3 x [r_min, r_max], simplified and time-allocated"},
    {"ompl_rrtstar", "RRTstar", "OMPL RRT* with the radius-regularised length objective"},
    {"ompl_informed_rrtstar", "InformedRRTstar",
     "OMPL Informed RRT* with the radius-regularised length objective"},
    {"ompl_bitstar", "BITstar", "OMPL BIT* with the radius-regularised length objective"},
    {"ompl_prmstar", "PRMstar", "OMPL PRM* with the radius-regularised length objective"},
    {"ompl_lazyprmstar", "LazyPRMstar", "OMPL Lazy PRM* with the radius-regularised length objective"},
    {"ompl_fmt", "FMT", "OMPL FMT* with the radius-regularised length objective"},
};

}  // namespace

void registerBuiltinFrontEnds(PluginRegistry& registry) {
  registry.addFrontEnd(
      "kinodynamic_astar",
      [](const Params& params) -> FrontEndPtr {
        return std::make_unique<KinodynamicAStar>(KinodynamicAStarConfig::fromParams(params));
      },
      "Scalable kinodynamic A* over position, radius and their rates (paper Sec. IV-A)");
  for (const GeometricEntry& e : kGeometric) {
    const std::string type = e.type, planner = e.planner;
    registry.addFrontEnd(
        type,
        [type, planner](const Params& params) -> FrontEndPtr {
          return std::make_unique<OmplGeometricFrontEnd>(readOmplGeometricConfig(planner, params), type);
        },
        e.description);
  }
  registry.addFrontEnd(
      "ompl_sst",
      [](const Params& params) -> FrontEndPtr {
        return std::make_unique<OmplSstFrontEnd>(OmplSstConfig::fromParams(params));
      },
      "OMPL SST (control-based) over the 8-D double integrator of position and radius");
}

}  // namespace morphplan
