#pragma once
// One registry for the three kinds of component (front-end, trajectory optimizer,
// controller): name -> factory. Built-ins are registered by explicit calls (see
// plugins/builtin_plugins.h), which survives static linking; third-party plugins come from
// shared libraries through one C entry point.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/params.h"
#include "plugins/api/controller.h"
#include "plugins/api/frontend.h"
#include "plugins/api/optimizer.h"

namespace morphplan {

/** Builds a component from its parameters. The factory reads what it needs from `params`;
 *  the registry rejects every key it did not read. */
template <class Component>
using PluginFactory = std::function<std::unique_ptr<Component>(const Params& params)>;

/** Registered components of each kind. */
class PluginRegistry {
 public:
  /** Adds a front-end; InputError if the name is taken. */
  void addFrontEnd(const std::string& name, PluginFactory<FrontEnd> factory,
                   const std::string& description = "");
  /** Adds a trajectory optimizer. */
  void addOptimizer(const std::string& name, PluginFactory<TrajectoryOptimizer> factory,
                    const std::string& description = "");
  /** Adds a controller. */
  void addController(const std::string& name, PluginFactory<Controller> factory,
                     const std::string& description = "");

  /** Creates a front-end; InputError listing the known names for an unknown type, or naming
   *  unknown parameter keys. */
  FrontEndPtr makeFrontEnd(const std::string& type, const Params& params) const;
  /** Creates an optimizer (errors as makeFrontEnd). */
  TrajectoryOptimizerPtr makeOptimizer(const std::string& type, const Params& params) const;
  /** Creates a controller (errors as makeFrontEnd). */
  ControllerPtr makeController(const std::string& type, const Params& params) const;

  /** Registered names, sorted. */
  std::vector<std::string> frontEndNames() const;
  std::vector<std::string> optimizerNames() const;
  std::vector<std::string> controllerNames() const;
  /** Description given at registration. */
  std::string describe(const std::string& name) const;

  /** Loads a plugin library: dlopen, then calls its `morphplan_register_plugins` entry point.
   *  InputError naming the path when it cannot be opened or lacks the entry point. */
  void loadLibrary(const std::string& path);

 private:
  template <class C>
  struct Entry {
    PluginFactory<C> factory;
    std::string description;
  };
  std::map<std::string, Entry<FrontEnd>> frontEnds_;
  std::map<std::string, Entry<TrajectoryOptimizer>> optimizers_;
  std::map<std::string, Entry<Controller>> controllers_;
  std::vector<std::shared_ptr<void>> libraries_;
};

}  // namespace morphplan

/** The C entry point every plugin library exports:
 *  `extern "C" int morphplan_register_plugins(morphplan::PluginRegistry* registry, int apiVersion)`.
 *  It returns 0 on success. apiVersion is MORPHPLAN_PLUGIN_API_VERSION of the host; a plugin
 *  built against another version should return non-zero. Version 2: PlanningProblem's stitched
 *  start and scene time, CollisionModels::moving, FrontEnd::handlesMovingObstacles and
 *  Controller::replaceReference (a plugin built against version 1 has another class layout). */
#define MORPHPLAN_PLUGIN_API_VERSION 2
extern "C" {
typedef int (*morphplan_register_plugins_fn)(morphplan::PluginRegistry* registry, int apiVersion);
}
