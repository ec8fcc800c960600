// The plugin registry's names: what plan() and track() accept as front-end, optimizer and
// controller types.
#include <pybind11/stl.h>

#include "core/errors.h"
#include "pipeline/builtin_plugins.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace morphplan::python {

void bindRegistry(py::module_& m) {
  m.def(
      "plugins",
      [](const std::vector<std::string>& libraries) {
        PluginRegistry registry = makeBuiltinRegistry();
        for (const std::string& path : libraries) registry.loadLibrary(path);
        py::dict d;
        d["frontends"] = registry.frontEndNames();
        d["optimizers"] = registry.optimizerNames();
        d["controllers"] = registry.controllerNames();
        return d;
      },
      py::arg("libraries") = std::vector<std::string>{},
      "Registered plugin names {'frontends', 'optimizers', 'controllers'} (built-ins plus the given "
      "plugin libraries)");
  m.def(
      "describe",
      [](const std::string& name) {
        const PluginRegistry registry = makeBuiltinRegistry();
        const std::string text = registry.describe(name);
        if (text.empty()) throw InputError(name, "unknown plugin (see plugins())");
        return text;
      },
      py::arg("name"), "A built-in plugin's description");
}

}  // namespace morphplan::python
