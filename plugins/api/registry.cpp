#include "plugins/api/registry.h"

#include <dlfcn.h>

#include "core/errors.h"

namespace morphplan {
namespace {

template <class Map>
std::vector<std::string> namesOf(const Map& map) {
  std::vector<std::string> out;
  for (const auto& kv : map) out.push_back(kv.first);
  return out;
}

template <class Map>
std::string joined(const Map& map) {
  std::string s;
  for (const auto& kv : map) s += (s.empty() ? "" : ", ") + kv.first;
  return s.empty() ? "none" : s;
}

template <class C, class Map>
std::unique_ptr<C> make(const Map& map, const char* kind, const std::string& type, const Params& params) {
  const auto it = map.find(type);
  if (it == map.end())
    throw InputError(params.context(),
                     std::string("unknown ") + kind + " type '" + type + "' (known: " + joined(map) + ")");
  std::unique_ptr<C> component = it->second.factory(params);
  params.finish();
  return component;
}

template <class Map, class Factory>
void add(Map& map, const char* kind, const std::string& name, Factory factory,
         const std::string& description) {
  if (name.empty()) throw InputError("plugin registry", std::string("empty ") + kind + " name");
  if (map.count(name))
    throw InputError("plugin registry", std::string(kind) + " '" + name + "' is registered twice");
  map[name] = {std::move(factory), description};
}

}  // namespace

void PluginRegistry::addFrontEnd(const std::string& name, PluginFactory<FrontEnd> factory,
                                 const std::string& description) {
  add(frontEnds_, "front-end", name, std::move(factory), description);
}
void PluginRegistry::addOptimizer(const std::string& name, PluginFactory<TrajectoryOptimizer> factory,
                                  const std::string& description) {
  add(optimizers_, "optimizer", name, std::move(factory), description);
}
void PluginRegistry::addController(const std::string& name, PluginFactory<Controller> factory,
                                   const std::string& description) {
  add(controllers_, "controller", name, std::move(factory), description);
}

FrontEndPtr PluginRegistry::makeFrontEnd(const std::string& type, const Params& params) const {
  return make<FrontEnd>(frontEnds_, "front-end", type, params);
}
TrajectoryOptimizerPtr PluginRegistry::makeOptimizer(const std::string& type, const Params& params) const {
  return make<TrajectoryOptimizer>(optimizers_, "optimizer", type, params);
}
ControllerPtr PluginRegistry::makeController(const std::string& type, const Params& params) const {
  return make<Controller>(controllers_, "controller", type, params);
}

std::vector<std::string> PluginRegistry::frontEndNames() const {
  return namesOf(frontEnds_);
}
std::vector<std::string> PluginRegistry::optimizerNames() const {
  return namesOf(optimizers_);
}
std::vector<std::string> PluginRegistry::controllerNames() const {
  return namesOf(controllers_);
}

std::string PluginRegistry::describe(const std::string& name) const {
  if (auto it = frontEnds_.find(name); it != frontEnds_.end()) return it->second.description;
  if (auto it = optimizers_.find(name); it != optimizers_.end()) return it->second.description;
  if (auto it = controllers_.find(name); it != controllers_.end()) return it->second.description;
  return "";
}

void PluginRegistry::loadLibrary(const std::string& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    throw InputError(path, std::string("cannot load plugin library: ") + (err ? err : "unknown error"));
  }
  // Closing the library would unmap factories still held in the maps, so it stays open
  // for the registry's lifetime.
  std::shared_ptr<void> guard(handle, [](void*) {});
  auto entry = reinterpret_cast<morphplan_register_plugins_fn>(dlsym(handle, "morphplan_register_plugins"));
  if (!entry) throw InputError(path, "plugin library has no morphplan_register_plugins entry point");
  const int rc = entry(this, MORPHPLAN_PLUGIN_API_VERSION);
  if (rc != 0) throw InputError(path, "plugin registration failed with code " + std::to_string(rc));
  libraries_.push_back(guard);
}

}  // namespace morphplan
